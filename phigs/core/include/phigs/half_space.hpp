#pragma once
/// \file Half-spaces, the pieces of a modelling clipping volume (ISO 9592 §4.5.3): a point and
/// a normal; the half-space holds the points x with (x − point)·normal ≥ 0, the side the
/// normal points to. A volume is the intersection of its half-spaces (none: all of WC).
#include <phigs/matrix.hpp>

#include <span>

namespace phigs {

struct HalfSpace3 {
  Point3 point{0.0};
  Vector3 normal{0.0, 0.0, 1.0};
  bool operator==(const HalfSpace3&) const = default;
};

/// A 2D half-plane of SET MODELLING CLIPPING VOLUME: in 3D the half-space through (x, y, 0)
/// with normal (nx, ny, 0).
struct HalfSpace {
  Point2 point{0.0};
  Vector2 normal{0.0, 1.0};
  bool operator==(const HalfSpace&) const = default;
};

inline HalfSpace3 expand2D(const HalfSpace& h) noexcept { return {Point3(h.point, 0.0), Vector3(h.normal, 0.0)}; }

/// h in the coordinates m maps to: the point by m, the normal by the inverse transpose of m's
/// linear part (so that it stays perpendicular to the plane under shears and unequal scales).
/// A singular m uses the cofactor matrix, the inverse transpose up to the determinant's factor.
HalfSpace3 transformHalfSpace(const HalfSpace3& h, const Matrix4& m) noexcept;

/// (x − point)·normal: ≥ 0 inside h.
inline double side(const HalfSpace3& h, const Point3& x) noexcept {
  const Vector3 d = x - h.point;
  return d.x * h.normal.x + d.y * h.normal.y + d.z * h.normal.z;
}

/// True when x is inside every half-space of the volume (always, for the empty list: all of WC).
inline bool inside(std::span<const HalfSpace3> volume, const Point3& x) noexcept {
  for (const HalfSpace3& h : volume)
    if (side(h, x) < 0.0) return false;
  return true;
}

}  // namespace phigs
