#include <phigs/error.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

using namespace phigs;

namespace {
std::vector<ErrorCode> allCodes() {
  std::vector<ErrorCode> codes;
  for (int n = -200; n <= 3000; ++n)
    if (n != 0 && errorText(static_cast<ErrorCode>(n)) != "unknown error") codes.push_back(static_cast<ErrorCode>(n));
  return codes;
}
}  // namespace

TEST(ErrorCode, IgnoringFunctionTextsMarkErrorsAndWarningsAreMarkedAsSuch) {
  const auto codes = allCodes();
  ASSERT_GT(codes.size(), 50u);
  for (ErrorCode c : codes) {
    const std::string text(errorText(c));
    if (isWarning(c)) {
      EXPECT_EQ(text.rfind("Warning", 0), 0u) << text;
    }
  }
  EXPECT_EQ(errorText(static_cast<ErrorCode>(12345)), "unknown error");
}

TEST(ErrorCode, TheDocumentedErrorTableListsEveryNumberWithItsText) {
  const char* root = std::getenv("PHIGS_SOURCE_DIR");
  ASSERT_NE(root, nullptr) << "PHIGS_SOURCE_DIR is set by CTest";
  std::ifstream file(std::string(root) + "/docs/errors.md");
  ASSERT_TRUE(file) << "docs/errors.md missing";
  std::stringstream content;
  content << file.rdbuf();
  const std::string doc = content.str();
  for (ErrorCode c : allCodes()) {
    const std::string row = "| " + std::to_string(static_cast<int>(c)) + " | ";
    const auto at = doc.find(row);
    ASSERT_NE(at, std::string::npos) << "no row for error " << static_cast<int>(c);
    const std::string line = doc.substr(at, doc.find('\n', at) - at);
    EXPECT_NE(line.find(std::string(errorText(c))), std::string::npos) << line;
  }
}
