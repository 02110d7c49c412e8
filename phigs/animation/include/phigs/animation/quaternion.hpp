#pragma once
/// \file Unit quaternions for orientation keys: SLERP along the shorter arc and Shoemake's
/// squad. Written here rather than taken from GLM 0.9.9.8, whose glm::mix goes the long way
/// round for keys in opposite hemispheres and whose glm::intermediate returns a zero
/// quaternion for symmetric neighbours (an uninitialised default in glm::exp).
#include <phigs/matrix.hpp>

#include <glm/gtc/quaternion.hpp>

namespace phigs::animation {

/// A rotation as a unit quaternion (w; x, y, z); GLM's constructor takes (w, x, y, z).
using Quaternion = glm::dquat;

/// An X3D SFRotation: a rotation by `angle` radians about `axis` (counter-clockwise looking
/// from the axis' tip towards the origin).
struct AxisAngle {
  Vector3 axis{0.0, 0.0, 1.0};
  double angle = 0.0;
  bool operator==(const AxisAngle&) const = default;
};

/// The quaternion of a rotation; a zero axis gives the identity.
Quaternion fromAxisAngle(const AxisAngle& rotation) noexcept;
/// The axis (unit) and angle in [0, π] of a rotation; the identity gives (0, 0, 1) and 0.
AxisAngle toAxisAngle(const Quaternion& q) noexcept;
/// The rotation of an orthonormal upper 3×3 (Shepperd's method: stable for every angle).
Quaternion fromRotationMatrix(const Matrix4& m) noexcept;
/// The 4×4 matrix of a rotation (column vectors: p' = R·p).
Matrix4 rotationMatrix(const Quaternion& q) noexcept;

/// SLERP: from `a` (u = 0) to `b` (u = 1) at constant angular speed along the shorter arc (b
/// is negated when a·b < 0: the same rotation). Where the two are within 1e-9 of each other it
/// falls back to a normalised lerp (sin θ → 0). The result is normalised.
Quaternion slerp(const Quaternion& a, const Quaternion& b, double u) noexcept;
/// SLERP along the arc from a to b as given, without choosing the shorter one (squad's inner
/// interpolations, whose keys are already in one hemisphere).
Quaternion slerpArc(const Quaternion& a, const Quaternion& b, double u) noexcept;

/// Shoemake's inner control point of key q between prev and next:
/// s = q · exp(−(log(q⁻¹·next) + log(q⁻¹·prev)) / 4). Neighbours are taken in q's hemisphere.
Quaternion squadInner(const Quaternion& prev, const Quaternion& q, const Quaternion& next) noexcept;
/// squad(q0, q1, s0, s1; h) = slerp(slerp(q0, q1, h), slerp(s0, s1, h), 2h(1 − h)).
Quaternion squad(const Quaternion& q0, const Quaternion& q1, const Quaternion& s0, const Quaternion& s1,
                 double h) noexcept;

/// The angle in [0, π] of the rotation from a to b.
double angleBetween(const Quaternion& a, const Quaternion& b) noexcept;

}  // namespace phigs::animation
