phigs_add_test(test_traverser SOURCES test_traverser.cpp LIBS phigs::traversal)
phigs_add_test(test_trace SOURCES test_trace.cpp LIBS phigs::traversal)
