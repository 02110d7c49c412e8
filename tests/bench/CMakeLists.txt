# The standard benchmark network (issue 5), shared by the benchmarks and the hardening tests.
add_library(phigs_bench_support STATIC standard_network.cpp)
target_include_directories(phigs_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phigs_bench_support PUBLIC phigs::traversal PRIVATE phigs_warnings)

# make_network B D [P]: the standard network as a structure program, for `phigs bench`.
add_executable(make_network make_network.cpp)
target_link_libraries(make_network PRIVATE phigs_bench_support phigs_warnings)

# Google Benchmark executables: not CTest tests (timings never assert). Run them all with
#   cmake --build <dir> --target bench        or        tests/bench/run.sh <dir>
if(PHIGS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  set(phigs_benchmarks bench_traversal bench_editing)
  foreach(name ${phigs_benchmarks})
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE phigs_bench_support phigs::script phigs::traversal benchmark::benchmark phigs_warnings)
  endforeach()
  add_custom_target(bench
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}
    DEPENDS ${phigs_benchmarks}
    USES_TERMINAL
    COMMENT "Running the phigs benchmarks")
endif()
