#pragma once
// Helpers shared by the command-line tests: runCli with string streams, the source tree, a
// scratch directory.
#include <phigs/cli/cli.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace phigs::cli::test {

namespace fs = std::filesystem;

/// What a command returned and printed.
struct Result {
  int code = 0;
  std::string out, err;
};

/// Runs `phigs ARGS` in this process (runCli), `input` as standard input.
inline Result phigsCommand(std::vector<std::string> args, const std::string& input = {}) {
  std::istringstream in(input);
  std::ostringstream out, err;
  Result r;
  r.code = runCli(args, Streams{in, out, err});
  r.out = out.str();
  r.err = err.str();
  return r;
}

/// A path below the source tree (PHIGS_SOURCE_DIR is set by CTest).
inline std::string source(const std::string& relative) {
  const char* root = std::getenv("PHIGS_SOURCE_DIR");
  return std::string(root ? root : ".") + "/" + relative;
}

/// A scratch directory removed at the end of the test.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("phigs_cli_test_" + std::to_string(::getpid()) + "_" +
                                              ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  static std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
};

}  // namespace phigs::cli::test
