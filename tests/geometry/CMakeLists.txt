phigs_add_test(test_tessellation SOURCES test_tessellation.cpp LIBS phigs::geometry)
phigs_add_test(test_hatch SOURCES test_hatch.cpp LIBS phigs::geometry)
phigs_add_test(test_plane SOURCES test_plane.cpp LIBS phigs::geometry)
