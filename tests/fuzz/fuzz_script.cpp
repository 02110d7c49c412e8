// libFuzzer target for the structure program parser and interpreter (clang only):
//   tests/fuzz/run_fuzzer.sh [SECONDS]
#include "fuzz_one_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  phigs::fuzz::fuzzOneInput(data, size);
  return 0;
}
