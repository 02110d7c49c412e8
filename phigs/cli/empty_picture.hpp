#pragma once
/// \file Why a picture shows nothing but its background (phigs render warns instead of
/// writing an empty PNG without a word).
#include <phigs/phigs.hpp>
#include <phigs/vtk/image.hpp>

#include <string>

namespace phigs::cli {

/// Empty if `picture` has a pixel other than the background (colour index 0 of `ws`).
/// Otherwise the reason, for a warning: nothing posted, nothing drawn by what is posted, or
/// everything outside the workstation window or its views' clip limits (with the NPC bounds of
/// the geometry), or else drawn in the background colour.
std::string emptyPictureReason(const Phigs& phigs, const Workstation& ws, const vtk::Image& picture);

}  // namespace phigs::cli
