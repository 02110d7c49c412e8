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
