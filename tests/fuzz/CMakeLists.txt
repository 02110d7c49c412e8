# The checked-in corpus runs as an ordinary test (and so under PHIGS_SANITIZE in CI).
phigs_add_test(test_fuzz_corpus SOURCES test_fuzz_corpus.cpp LIBS phigs::script)

# The libFuzzer target needs clang: configure with CXX=clang++ -DPHIGS_BUILD_FUZZERS=ON (the
# option lives in the top-level CMakeLists.txt, which instruments the libraries), or simply run
# tests/fuzz/run_fuzzer.sh.
if(PHIGS_BUILD_FUZZERS)
  add_executable(fuzz_script fuzz_script.cpp)
  target_link_libraries(fuzz_script PRIVATE phigs::script phigs_warnings)
  target_compile_options(fuzz_script PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_script PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
