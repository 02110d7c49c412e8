#pragma once
/// \file What a file name says: its extension, as the commands and workstations choose a
/// format by it (".PNG" and ".png" are one).
#include <string>
#include <string_view>

namespace phigs::files {

/// The extension of the last path component, lower-case, with its dot (".png"); empty when the
/// name has none ("out", "dir.d/out", ".hidden" has none either, as std::filesystem says).
std::string extensionOf(std::string_view path);

}  // namespace phigs::files
