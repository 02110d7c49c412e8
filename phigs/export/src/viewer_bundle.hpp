#pragma once
// The viewer script of the HTML page and three.js's licence, compiled in from the source that
// phigs/export/web/bundle.mjs generates at build time (empty when the build had no viewer).
#include <string_view>

namespace phigs::exporting::detail {

std::string_view viewerScript() noexcept;
std::string_view viewerLicence() noexcept;

}  // namespace phigs::exporting::detail
