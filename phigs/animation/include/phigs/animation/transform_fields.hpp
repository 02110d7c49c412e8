#pragma once
/// \file The fields of an X3D Transform, and the matrix they make:
/// M = T · C · R · SR · S · SR⁻¹ · C⁻¹ (column vectors: un-centre, rotate into the scale frame,
/// scale, rotate back, rotate, re-centre, translate).
#include <phigs/animation/quaternion.hpp>

namespace phigs::animation {

struct TransformFields {
  Vector3 translation{0.0};
  Quaternion rotation{1.0, 0.0, 0.0, 0.0};
  Vector3 scale{1.0};
  Quaternion scaleOrientation{1.0, 0.0, 0.0, 0.0};
  Vector3 centre{0.0};
  bool operator==(const TransformFields&) const = default;
};

Matrix4 transformMatrix(const TransformFields& fields) noexcept;

}  // namespace phigs::animation
