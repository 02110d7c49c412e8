#pragma once
/// \file Interpolators (X3D semantics): keys t0 ≤ t1 ≤ … with one key value each; the value
/// at fraction t is the first key value for t ≤ t0, the last for t ≥ t(n−1), and in between
/// the interpolant of the segment holding t. A repeated key is a step (the value at it is the
/// right-hand one). Keys are validated when an interpolator is made (makeInterpolator).
#include <phigs/animation/quaternion.hpp>
#include <phigs/workstation.hpp>

#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace phigs::animation {

/// A malformed animation: bad keys, a route between the wrong types, a cycle, a target that
/// does not exist. The message says which and why.
class AnimationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The values that flow along routes.
enum class ValueType { Scalar, Vector, Colour, Rotation };
using Value = std::variant<double, Vector3, Colour, Quaternion>;
/// "scalar", "vector", "colour", "rotation".
const char* toString(ValueType type) noexcept;
ValueType typeOf(const Value& value) noexcept;

/// ScalarInterpolator: linear.
struct ScalarInterpolator {
  std::vector<double> keys;
  std::vector<double> values;
};
/// PositionInterpolator: linear in each coordinate.
struct PositionInterpolator {
  std::vector<double> keys;
  std::vector<Vector3> values;
};
/// ColorInterpolator: linear in HSV, hue the shorter way round the colour circle (a grey key
/// takes the other key's hue); values are RGB in [0, 1].
struct ColourInterpolator {
  std::vector<double> keys;
  std::vector<Colour> values;
};
/// OrientationInterpolator: SLERP along the shorter arc between successive keys.
struct OrientationInterpolator {
  std::vector<double> keys;
  std::vector<AxisAngle> values;
};
/// SquadOrientationInterpolator: Shoemake's squad through the keys (C¹ at the keys); the end
/// keys are their own inner points. Equal spacing about one axis gives exactly SLERP.
struct SquadOrientationInterpolator {
  std::vector<double> keys;
  std::vector<AxisAngle> values;
};
/// Tension, continuity and bias of one key of a Kochanek–Bartels spline, each in [−1, 1].
struct SplineParameters {
  double tension = 0.0, continuity = 0.0, bias = 0.0;
  bool operator==(const SplineParameters&) const = default;
};
/// A Kochanek–Bartels spline through the positions: cubic Hermite segments whose tangents come
/// from the neighbouring keys, scaled for non-uniform key spacing (Kochanek & Bartels 1984 §4);
/// all parameters 0 is Catmull–Rom. `parameters`: none (all 0), or one per key. The missing
/// neighbour of an end key is its mirror image (the end tangent follows the end chord).
struct SplinePositionInterpolator {
  std::vector<double> keys;
  std::vector<Vector3> values;
  std::vector<SplineParameters> parameters;
};
/// The teaching contrast to SLERP: roll, pitch and yaw (radians, about x, y, z) interpolated
/// linearly, the orientation being Rz(yaw)·Ry(pitch)·Rx(roll). Its in-betweens leave the
/// great circle between the keys (docs/animation.md shows by how much).
struct EulerOrientationInterpolator {
  std::vector<double> keys;
  std::vector<Vector3> rollPitchYaw;
};

using Interpolator =
    std::variant<ScalarInterpolator, PositionInterpolator, ColourInterpolator, OrientationInterpolator,
                 SquadOrientationInterpolator, SplinePositionInterpolator, EulerOrientationInterpolator>;

/// The interpolator, validated: at least one key, keys finite and non-decreasing, as many key
/// values (and spline parameters, if any) as keys, values finite, parameters in [−1, 1],
/// rotation axes not zero. Throws AnimationError naming the interpolator `name`.
Interpolator makeInterpolator(Interpolator interpolator, const std::string& name = "interpolator");

/// What an interpolator sends (its value_changed type).
ValueType outputType(const Interpolator& interpolator) noexcept;
/// The value at `fraction` (a validated interpolator).
Value evaluate(const Interpolator& interpolator, double fraction);

/// The orientation of a roll–pitch–yaw triple: Rz(yaw)·Ry(pitch)·Rx(roll).
Quaternion fromRollPitchYaw(const Vector3& rollPitchYaw) noexcept;
/// RGB ↔ HSV (hue in [0, 1), as in X3D's rule).
Vector3 hsvFromRgb(const Colour& c) noexcept;
Colour rgbFromHsv(const Vector3& hsv) noexcept;

}  // namespace phigs::animation
