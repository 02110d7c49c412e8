// libFuzzer target for the archive reader (clang only):
//   tests/fuzz/run_fuzzer.sh [SECONDS] [BUILD_DIR] archive
// Runs in an empty scratch directory of its own, which must stay empty.
#include "fuzz_archive_input.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("phigs-fuzz-archive-" + std::to_string(::getpid()));
  std::filesystem::create_directories(scratch);
  std::filesystem::current_path(scratch);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  phigs::fuzz::readArchiveInput(data, size);
  return 0;
}
