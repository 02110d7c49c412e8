phigs_add_test(test_tessellation SOURCES test_tessellation.cpp LIBS phigs::geometry)
