// docs/script.md cannot rot: every statement and matrix function has a section, and every
// line of every `phs` example is a line of a program in structures/ (which the suite runs).
#include "script_test_support.hpp"

#include <phigs/script/statements.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

using namespace phigs::script;

namespace {

std::string trimmed(const std::string& line) {
  const auto first = line.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

} // namespace

TEST(Docs, EveryStatementAndMatrixFunctionHasASection) {
  const std::string docs = test::sourceFile("docs/script.md");
  ASSERT_FALSE(docs.empty());
  for (const auto& [name, info] : statementTable()) EXPECT_NE(docs.find("\n#### " + name + "\n"), std::string::npos) << name;
  for (const auto& [name, info] : matrixFunctionTable()) EXPECT_NE(docs.find("\n#### " + name + "\n"), std::string::npos) << name;
}

TEST(Docs, EveryExampleLineIsALineOfAShippedProgram) {
  std::set<std::string> shipped;
  const char* root = std::getenv("PHIGS_SOURCE_DIR");
  for (const auto& entry : std::filesystem::directory_iterator(std::string(root ? root : ".") + "/structures"))
    for (const std::string& line : lines(test::sourceFile("structures/" + entry.path().filename().string())))
      shipped.insert(trimmed(line));
  bool inExample = false;
  int checked = 0;
  for (const std::string& line : lines(test::sourceFile("docs/script.md"))) {
    if (line == "```phs") { inExample = true; continue; }
    if (line == "```") { inExample = false; continue; }
    if (!inExample || trimmed(line).empty()) continue;
    EXPECT_TRUE(shipped.contains(trimmed(line))) << line;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// Docs and comments speak of the project alone: no path out of the repository (the research
// notes it was built from live beside it, not in it), so a reader of a fresh clone can follow
// every reference.
TEST(Docs, NoFileReferencesAPathOutsideTheRepository) {
  const char* root = std::getenv("PHIGS_SOURCE_DIR");
  const std::filesystem::path top(root ? root : ".");
  // Spelled in pieces so that this file does not match itself.
  const std::vector<std::string> outside = {std::string("../sha") + "red", std::string("shared/refe") + "rence",
                                            std::string("vtk-") + "notes", std::string("vtk-wave2-") + "notes",
                                            std::string("phigs-seman") + "tics.md", std::string("animation-and-") + "users",
                                            std::string("web-export-") + "notes"};
  int files = 0;
  for (const char* folder : {"docs", "phigs", "tests", "examples", "structures", ".ci"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(top / folder)) {
      if (!entry.is_regular_file()) continue;
      const std::string ext = entry.path().extension().string();
      if (ext != ".md" && ext != ".cpp" && ext != ".hpp" && ext != ".phs" && ext != ".txt" && ext != ".in" &&
          ext != ".sh" && ext != ".h" && ext != ".c" && entry.path().filename() != "setup" &&
          entry.path().filename() != "test")
        continue;
      const std::string text = test::sourceFile(std::filesystem::relative(entry.path(), top).string());
      for (const std::string& s : outside) EXPECT_EQ(text.find(s), std::string::npos) << entry.path() << ": " << s;
      ++files;
    }
  }
  for (const char* file : {"README.md", "CMakeLists.txt"}) {
    const std::string text = test::sourceFile(file);
    for (const std::string& s : outside) EXPECT_EQ(text.find(s), std::string::npos) << file << ": " << s;
  }
  EXPECT_GT(files, 100);
}
