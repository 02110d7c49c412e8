phigs_add_test(test_traverser SOURCES test_traverser.cpp LIBS phigs::traversal)
phigs_add_test(test_trace SOURCES test_trace.cpp LIBS phigs::traversal)
phigs_add_test(test_spatial_search SOURCES test_spatial_search.cpp LIBS phigs::traversal)
