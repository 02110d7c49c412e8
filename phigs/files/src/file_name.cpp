#include <phigs/files/file_name.hpp>

#include <cctype>
#include <filesystem>

namespace phigs::files {

std::string extensionOf(std::string_view path) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

}  // namespace phigs::files
