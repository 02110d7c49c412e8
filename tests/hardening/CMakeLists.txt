# Hardening: model-based randomized tests, depth and size limits, cycle refusal.
phigs_add_test(test_editing_model SOURCES test_editing_model.cpp LIBS phigs::core)
phigs_add_test(test_traversal_model SOURCES test_traversal_model.cpp LIBS phigs::traversal)
phigs_add_test(test_regressions SOURCES test_regressions.cpp LIBS phigs::core)
phigs_add_test(test_posting_model SOURCES test_posting_model.cpp LIBS phigs::core)
phigs_add_test(test_depth_and_size SOURCES test_depth_and_size.cpp LIBS phigs::script phigs::traversal)
if(TARGET phigs_cli)
  find_package(nlohmann_json 3 REQUIRED)
  phigs_add_test(test_benchmark_program SOURCES test_benchmark_program.cpp
    LIBS phigs_bench_support phigs::cli nlohmann_json::nlohmann_json)
endif()
