phigs_add_test(test_matrix SOURCES test_matrix.cpp LIBS phigs::core)
phigs_add_test(test_element SOURCES test_element.cpp LIBS phigs::core)
phigs_add_test(test_structure_store SOURCES test_structure_store.cpp LIBS phigs::core)
phigs_add_test(test_phigs SOURCES test_phigs.cpp LIBS phigs::core)
