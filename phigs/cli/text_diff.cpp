#include <phigs/cli/text_diff.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace phigs::cli {

namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      out.push_back(text.substr(start) + "  (no newline at end)");
      break;
    }
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string unifiedDiff(const std::string& expected, const std::string& actual) {
  if (expected == actual) return {};
  const std::vector<std::string> a = lines(expected), b = lines(actual);
  // Common prefix and suffix first, so the quadratic part only sees the changed middle.
  std::size_t prefix = 0;
  while (prefix < a.size() && prefix < b.size() && a[prefix] == b[prefix]) ++prefix;
  std::size_t suffix = 0;
  while (suffix < a.size() - prefix && suffix < b.size() - prefix &&
         a[a.size() - 1 - suffix] == b[b.size() - 1 - suffix])
    ++suffix;
  const std::size_t n = a.size() - prefix - suffix, m = b.size() - prefix - suffix;
  // Edit script: ' ' keep, '-' from a, '+' from b.
  std::vector<std::pair<char, std::string>> script;
  for (std::size_t i = 0; i < prefix; ++i) script.emplace_back(' ', a[i]);
  if (n * m <= 4'000'000) {
    std::vector<std::vector<std::uint32_t>> lcs(n + 1, std::vector<std::uint32_t>(m + 1, 0));
    for (std::size_t i = n; i-- > 0;)
      for (std::size_t j = m; j-- > 0;)
        lcs[i][j] = a[prefix + i] == b[prefix + j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {
      if (i < n && j < m && a[prefix + i] == b[prefix + j]) {
        script.emplace_back(' ', a[prefix + i]);
        ++i, ++j;
      } else if (j < m && (i == n || lcs[i][j + 1] > lcs[i + 1][j])) {
        script.emplace_back('+', b[prefix + j++]);
      } else {
        script.emplace_back('-', a[prefix + i++]);
      }
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) script.emplace_back('-', a[prefix + i]);
    for (std::size_t j = 0; j < m; ++j) script.emplace_back('+', b[prefix + j]);
  }
  for (std::size_t i = a.size() - suffix; i < a.size(); ++i) script.emplace_back(' ', a[i]);

  constexpr std::size_t context = 2;
  std::string out;
  std::size_t lastPrinted = 0;  // index+1 of the last script entry printed
  for (std::size_t k = 0; k < script.size(); ++k) {
    if (script[k].first != ' ') {
      const std::size_t from = std::max(lastPrinted, k >= context ? k - context : 0);
      if (from > lastPrinted || lastPrinted == 0) {
        std::size_t line = 1;
        for (std::size_t q = 0; q < from; ++q) line += script[q].first != '+';
        out += "@@ line " + std::to_string(line) + " @@\n";
      }
      std::size_t end = k;
      // Extend through this change and trailing context (merging nearby changes).
      std::size_t quiet = 0;
      while (end < script.size() && quiet <= context) {
        quiet = script[end].first == ' ' ? quiet + 1 : 0;
        ++end;
      }
      if (quiet > context) --end;
      for (std::size_t q = from; q < end; ++q) out += std::string(1, script[q].first) + script[q].second + "\n";
      lastPrinted = end;
      k = end - 1;
    }
  }
  return out;
}

}  // namespace phigs::cli
