#pragma once
/// \file Text inside the markup files phigs writes (X3D, SVG, HTML): one escaping for all, so a
/// structure's text cannot end an attribute, open an element or make the file unreadable.
#include <string>
#include <string_view>

namespace phigs::files {

/// `text` as XML 1.0 character data, usable in elements and in attributes quoted either way:
/// & < > " ' become entities, C0 control characters (which XML 1.0 cannot hold) spaces, and bytes
/// that are not well-formed UTF-8 U+FFFD (a parser rejects the whole file otherwise).
std::string xmlText(std::string_view text);

}  // namespace phigs::files
