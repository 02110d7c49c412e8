# The checked-in corpus runs as an ordinary test (and so under PHIGS_SANITIZE in CI).
phigs_add_test(test_fuzz_corpus SOURCES test_fuzz_corpus.cpp LIBS phigs::script phigs::traversal)

# The libFuzzer target needs clang: configure with CXX=clang++ -DPHIGS_BUILD_FUZZERS=ON (the
# option lives in the top-level CMakeLists.txt, which instruments the libraries), or simply run
# tests/fuzz/run_fuzzer.sh.
if(PHIGS_BUILD_FUZZERS)
  foreach(fuzzer fuzz_script fuzz_archive)
    add_executable(${fuzzer} ${fuzzer}.cpp)
    target_link_libraries(${fuzzer} PRIVATE phigs::script phigs::traversal phigs_warnings)
    target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
