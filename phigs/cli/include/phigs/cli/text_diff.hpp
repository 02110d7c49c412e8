#pragma once
/// \file A readable line diff for `phigs check`.
#include <string>

namespace phigs::cli {

/// Lines only in `expected` prefixed "-", only in `actual` "+", with up to two lines of context
/// around each change ("@@ line N @@" headers). Empty when the texts are equal.
std::string unifiedDiff(const std::string& expected, const std::string& actual);

}  // namespace phigs::cli
