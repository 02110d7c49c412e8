#pragma once
/// \file The plane of a planar area, as the workstation and the exporters project it for
/// tessellation and lay patterns on it.
#include <phigs/matrix.hpp>

#include <vector>

namespace phigs::geometry {

/// A normal (not unit length) of the plane of the contours. Newell's vector — the area-weighted
/// normal — unless the signed areas of the parts cancel, as the two lobes of a bow tie do; then
/// the normal of the plane through three spread-out points. Zero when the points are collinear
/// (or there are none).
Vector3 areaNormal(const std::vector<std::vector<Point3>>& contours);

}  // namespace phigs::geometry
