#pragma once
// Helpers shared by the script tests: run a program text in a fresh session and keep what
// it printed.
#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>
#include <phigs/trace.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <unistd.h>

namespace phigs::script::test {

/// A session plus the program's text (kept alive: locations point into it).
struct ScriptRun {
  explicit ScriptRun(ScriptOptions options = {}, ScriptHooks hooks = {})
      : interpreter(phigs, std::move(options), std::move(hooks), out, err) {
    registerTraceWorkstation(phigs);
  }
  /// Parses and runs `text` as file "test.phs".
  ScriptRun& operator()(std::string text) {
    sources.push_back(std::make_unique<SourceFile>(SourceFile{"test.phs", std::move(text)}));
    interpreter.run(parse(*sources.back()));
    return *this;
  }
  std::ostringstream out, err;
  Phigs phigs;
  Interpreter interpreter;
  std::vector<std::unique_ptr<SourceFile>> sources;
};

/// The ScriptError's full diagnostic when running `text` fails, or "" when it runs.
inline std::string failure(const std::string& text, ScriptOptions options = {}) {
  try {
    ScriptRun run(options);
    run(text);
  } catch (const ScriptError& e) {
    return e.diagnostic();
  }
  return {};
}

/// The text of a file below the source tree (PHIGS_SOURCE_DIR is set by CTest).
inline std::string sourceFile(const std::string& relative) {
  const char* root = std::getenv("PHIGS_SOURCE_DIR");
  std::ifstream in(std::string(root ? root : ".") + "/" + relative, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A scratch directory for archive files, removed at the end of the test.
struct ArchiveDir {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("phigs_archive_file_" + std::to_string(::getpid()) + "_" +
                                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
  ArchiveDir() { std::filesystem::create_directories(dir); }
  ~ArchiveDir() { std::filesystem::remove_all(dir); }
  std::string path(const std::string& name = "a.phs") const { return (dir / name).string(); }
};

inline const char* shippedPrograms[] = {"example_19_1", "example_19_1_numeric", "human_body", "car", "robot_arm",
                                        "tour"};

}  // namespace phigs::script::test
