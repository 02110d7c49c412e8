// docs/script.md cannot rot: every statement and matrix function has a section, and every
// line of every `phs` example is a line of a program in structures/ (which the suite runs).
#include "script_test_support.hpp"

#include <phigs/script/statements.hpp>

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <iostream>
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

}  // namespace

TEST(Docs, EveryStatementAndMatrixFunctionHasASection) {
  const std::string docs = test::sourceFile("docs/script.md");
  ASSERT_FALSE(docs.empty());
  for (const auto& [name, info] : statementTable())
    EXPECT_NE(docs.find("\n#### " + name + "\n"), std::string::npos) << name;
  for (const auto& [name, info] : matrixFunctionTable())
    EXPECT_NE(docs.find("\n#### " + name + "\n"), std::string::npos) << name;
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
    if (line == "```phs") {
      inExample = true;
      continue;
    }
    if (line == "```") {
      inExample = false;
      continue;
    }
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
  const std::vector<std::string> outside = {
      std::string("../sha") + "red",          std::string("shared/refe") + "rence",
      std::string("vtk-") + "notes",          std::string("vtk-wave2-") + "notes",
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

namespace {
/// The cells of a Markdown table row "| a | b | c |", trimmed; empty for other lines.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  if (line.size() < 2 || line.front() != '|') return out;
  std::size_t start = 1;
  for (std::size_t bar; (bar = line.find('|', start)) != std::string::npos; start = bar + 1)
    out.push_back(trimmed(line.substr(start, bar - start)));
  return out;
}
std::string unquoted(const std::string& cell) {
  return cell.size() >= 2 && cell.front() == '`' && cell.back() == '`' ? cell.substr(1, cell.size() - 2) : cell;
}
/// The functions <phigs/phigs.h> declares: "PHIGS_C_API <type> name(".
std::set<std::string> declaredCFunctions() {
  std::set<std::string> out;
  const std::string header = test::sourceFile("phigs/c/include/phigs/phigs.h");
  const std::string api = "PHIGS_C_API ";
  for (std::size_t at = header.find(api); at != std::string::npos; at = header.find(api, at + 1)) {
    const std::size_t paren = header.find('(', at);
    std::size_t begin = paren;
    while (begin > at && (std::isalnum(static_cast<unsigned char>(header[begin - 1])) || header[begin - 1] == '_'))
      --begin;
    const std::string name = header.substr(begin, paren - begin);
    if (name.starts_with("p")) out.insert(name);  // not the macro's own definition
  }
  return out;
}
}  // namespace

// docs/phigs-mapping.md lists every ISO 9592-1 function with its status. A row says "yes" exactly
// when <phigs/phigs.h> declares its binding function, its script column says "yes" exactly when
// the language has the statement, and a missing function gives its reason.
TEST(Docs, TheTableOfEveryIsoFunctionAgreesWithTheHeaderAndTheLanguage) {
  const std::string docs = test::sourceFile("docs/phigs-mapping.md");
  const std::size_t section = docs.find("\n## Every ISO 9592-1 function\n");
  ASSERT_NE(section, std::string::npos);
  const std::set<std::string> declared = declaredCFunctions();
  ASSERT_GT(declared.size(), 150u);
  std::set<std::string> listed;
  int rows = 0, missing = 0;
  for (const std::string& line : lines(docs.substr(section))) {
    const std::vector<std::string> c = cells(line);
    if (c.size() != 4 || c[0] == "ISO function" || c[0].starts_with("---")) continue;
    ++rows;
    const std::string binding = unquoted(c[1]);
    listed.insert(binding);
    const bool yes = c[3] == "yes";
    EXPECT_EQ(yes, declared.contains(binding)) << c[0] << ": status " << c[3];
    if (!yes) {
      ++missing;
      EXPECT_TRUE(c[3].starts_with("missing: ") && c[3].size() > 20) << c[0] << ": a missing function needs its reason";
    }
    const bool statement = statementTable().contains(c[0]) || matrixFunctionTable().contains(c[0]);
    EXPECT_EQ(c[2] == "yes", statement) << c[0] << ": script column " << c[2];
  }
  EXPECT_GE(rows, 319);
  // The rest of what the header declares belongs to the binding itself (stores, handlers, ...)
  // and is in docs/c-binding.md's function table, as is every row here that says yes.
  const std::string binding = test::sourceFile("docs/c-binding.md");
  const std::size_t functions = binding.find("\n## Functions\n"), missingSection = binding.find("\n### Missing\n");
  ASSERT_LT(functions, missingSection);
  const std::string done = binding.substr(functions, missingSection - functions);
  for (const std::string& f : declared)
    EXPECT_NE(done.find("`" + f + "`"), std::string::npos) << f << " is not in docs/c-binding.md's function table";
  for (const std::string& line : lines(binding.substr(missingSection))) {  // nothing declared is listed as missing
    const std::vector<std::string> row = cells(line);
    if (row.empty()) continue;
    for (const std::string& f : declared)
      EXPECT_EQ(row[0].find("`" + f + "`"), std::string::npos) << f << " is declared but listed as missing";
  }
  std::cout << rows << " ISO functions, " << rows - missing << " in the library, " << missing << " missing\n";
}

TEST(Docs, ThePredefinedBundlesAreTheOnesAWorkstationOpensWith) {
  const std::string docs = test::sourceFile("docs/vtk.md");
  const std::size_t section = docs.find("\n## Bundles\n");
  ASSERT_NE(section, std::string::npos);
  // Each row, as INQUIRE ... REPRESENTATION prints it, against a fresh workstation's answer.
  std::string script = "OPEN WORKSTATION (1)\n", expected;
  std::size_t rows = 0;
  for (const std::string& line : lines(docs.substr(section, docs.find("\n## ", section + 1) - section))) {
    const std::vector<std::string> c = cells(line);
    if (c.size() != 3 || c[0] == "Bundle" || c[0].starts_with("---")) continue;
    ++rows;
    script += "INQUIRE " + c[0] + " REPRESENTATION (1, " + c[1] + ", SET)\n";
    expected += c[0] + " REPRESENTATION 1 " + c[1] + ": " + c[2] + "\n";
  }
  test::ScriptRun run;
  run(script);
  EXPECT_EQ(run.err.str(), "");
  EXPECT_EQ(run.out.str(), expected);
  const phigs::BundleTables& t = phigs::predefinedBundles();
  EXPECT_EQ(rows, t.polyline.size() + t.polymarker.size() + t.text.size() + t.interior.size() + t.edge.size());
}
