#pragma once
// Private to phigs/files: how messages write a size limit.
#include <cstdint>
#include <string>

namespace phigs::files {

/// "64 MiB" for whole mebibytes, else "N bytes".
inline std::string sizeText(std::uint64_t bytes) {
  constexpr std::uint64_t mebibyte = std::uint64_t{1} << 20;
  return bytes % mebibyte == 0 ? std::to_string(bytes / mebibyte) + " MiB" : std::to_string(bytes) + " bytes";
}

}  // namespace phigs::files
