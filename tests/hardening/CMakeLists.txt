# Hardening: model-based randomized tests, depth and size limits, cycle refusal.
phigs_add_test(test_editing_model SOURCES test_editing_model.cpp LIBS phigs::core)
phigs_add_test(test_traversal_model SOURCES test_traversal_model.cpp LIBS phigs::traversal)
phigs_add_test(test_regressions SOURCES test_regressions.cpp LIBS phigs::core)
phigs_add_test(test_depth_and_size SOURCES test_depth_and_size.cpp LIBS phigs::script)
