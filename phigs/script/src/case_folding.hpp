#pragma once
// Private to phigs::script: keywords, statement names and element type names are ASCII and
// case-insensitive; these fold them (bytes above 127 are left as they are).
#include <cctype>
#include <string>
#include <string_view>

namespace phigs::script::detail {

inline std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

inline std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace phigs::script::detail
