// Interpolators: X3D's piecewise rule (clamping, steps at repeated keys), Kochanek–Bartels with
// non-uniform key spacing (oracle checked against VTK's vtkKochanekSpline), HSV colours, SLERP
// against Euler-angle interpolation (the lecture notes' figures), and the validation messages.
#include <phigs/animation/interpolators.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace phigs;
using namespace phigs::animation;

namespace {
constexpr double pi = std::numbers::pi;
constexpr double degree = pi / 180;

double scalarAt(const Interpolator& p, double t) { return std::get<double>(evaluate(p, t)); }
Vector3 vectorAt(const Interpolator& p, double t) { return std::get<Vector3>(evaluate(p, t)); }
Quaternion rotationAt(const Interpolator& p, double t) { return std::get<Quaternion>(evaluate(p, t)); }

/// Keys (t, v) = (0,0), (1,1), (3,3), (4,2) in x; the segment [1, 3] is twice as long as its neighbours.
Interpolator kb(SplineParameters at1 = {}, SplineParameters at2 = {}) {
  SplinePositionInterpolator p;
  p.keys = {0, 1, 3, 4};
  p.values = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {2, 0, 0}};
  p.parameters = {{}, at1, at2, {}};
  return makeInterpolator(p, "kb");
}

std::string messageOf(const Interpolator& p) {
  try {
    makeInterpolator(p, "arm");
  } catch (const AnimationError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Interpolators, ValuesAreClampedOutsideTheKeysAndLinearBetween) {
  const Interpolator p = makeInterpolator(ScalarInterpolator{{0.2, 0.6}, {10, 20}});
  EXPECT_EQ(scalarAt(p, -1), 10);
  EXPECT_EQ(scalarAt(p, 0.2), 10);
  EXPECT_DOUBLE_EQ(scalarAt(p, 0.3), 12.5);
  EXPECT_EQ(scalarAt(p, 0.6), 20);
  EXPECT_EQ(scalarAt(p, 7), 20);
  EXPECT_EQ(scalarAt(makeInterpolator(ScalarInterpolator{{0.5}, {3}}), 0.9), 3);  // one key: a constant
}

TEST(Interpolators, ARepeatedKeyIsAStepWhoseValueAtTheKeyIsTheRightHandOne) {
  const Interpolator p =
      makeInterpolator(PositionInterpolator{{0, 0.5, 0.5, 1}, {{0, 0, 0}, {1, 0, 0}, {5, 0, 0}, {6, 0, 0}}});
  EXPECT_DOUBLE_EQ(vectorAt(p, 0.25).x, 0.5);
  EXPECT_DOUBLE_EQ(vectorAt(p, 0.5).x, 5);
  EXPECT_DOUBLE_EQ(vectorAt(p, 0.75).x, 5.5);
}

TEST(Interpolators, KochanekBartelsAdjustsTangentsForNonUniformKeySpacing) {
  // Oracle (vtkKochanekSpline, and by hand): without the adjustment v(2) would be 2.125.
  EXPECT_NEAR(vectorAt(kb(), 1.5).x, 1.5625, 1e-12);
  EXPECT_NEAR(vectorAt(kb(), 2.0).x, 2.166667, 1e-6);
  EXPECT_NEAR(vectorAt(kb(), 2.5).x, 2.6875, 1e-12);
  EXPECT_NEAR(vectorAt(kb({0.5, 0, 0}, {0.5, 0, 0}), 2.0).x, 2.083333, 1e-6);  // tension
  EXPECT_NEAR(vectorAt(kb({0, 0, 1}, {0, 0, 1}), 2.0).x, 1.833333, 1e-6);      // bias
  EXPECT_NEAR(vectorAt(kb({0, -1, 0}, {0, -1, 0}), 2.0).x, 2.0, 1e-12);        // continuity
  EXPECT_EQ(vectorAt(kb(), 3.0).x, 3.0);                                       // through the keys
}

TEST(Interpolators, KochanekBartelsWithZeroParametersAndUniformKeysIsCatmullRom) {
  SplinePositionInterpolator p;
  p.keys = {0, 1, 2, 3};
  p.values = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 0}};
  const Interpolator spline = makeInterpolator(p);
  for (double s : {0.2, 0.5, 0.9}) {  // segment [1, 2]: 0.5·[2P1 + (−P0+P2)s + (2P0−5P1+4P2−P3)s² + (−P0+3P1−3P2+P3)s³]
    const Vector3 p0 = p.values[0], p1 = p.values[1], p2 = p.values[2], p3 = p.values[3];
    const Vector3 cr = 0.5 * (2.0 * p1 + (p2 - p0) * s + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * (s * s) +
                              (3.0 * p1 - p0 - 3.0 * p2 + p3) * (s * s * s));
    EXPECT_LT(glm::length(vectorAt(spline, 1 + s) - cr), 1e-12);
  }
}

TEST(Interpolators, ColoursAreInterpolatedInHsvTheShorterWayRound) {
  const Interpolator p = makeInterpolator(ColourInterpolator{{0, 1}, {{1, 0, 0}, {0, 0, 1}}});
  const Colour mid = std::get<Colour>(evaluate(p, 0.5));  // red → blue through magenta, not green
  EXPECT_NEAR(mid.red, 1, 1e-12);
  EXPECT_NEAR(mid.green, 0, 1e-12);
  EXPECT_NEAR(mid.blue, 1, 1e-12);
  const Colour toGrey =
      std::get<Colour>(evaluate(makeInterpolator(ColourInterpolator{{0, 1}, {{1, 0, 0}, {0.5, 0.5, 0.5}}}), 0.5));
  EXPECT_NEAR(toGrey.green, toGrey.blue, 1e-12);  // a grey keeps red's hue
  EXPECT_GT(toGrey.red, toGrey.green);
}

TEST(Interpolators, SlerpStaysOnTheGreatCircleWhereEulerAnglesLeaveIt) {
  // Oracle A of the notes: 0° → 120° about (1,1,1). Roll–pitch–yaw (90°, 0, 90°) is that rotation.
  const Interpolator slerp =
      makeInterpolator(OrientationInterpolator{{0, 1}, {{{0, 0, 1}, 0}, {{1, 1, 1}, 2 * pi / 3}}});
  const Interpolator euler =
      makeInterpolator(EulerOrientationInterpolator{{0, 1}, {{0, 0, 0}, {90 * degree, 0, 90 * degree}}});
  const Vector3 n = glm::normalize(Vector3(1, 1, 1));
  const Quaternion end = rotationAt(euler, 1);
  EXPECT_NEAR(toAxisAngle(end).angle, 2 * pi / 3, 1e-12);
  EXPECT_LT(glm::length(toAxisAngle(end).axis - n), 1e-12);
  const Quaternion s = rotationAt(slerp, 0.25);  // 30° about n: (0.9659, 0.1494, 0.1494, 0.1494)
  EXPECT_NEAR(s.w, 0.9659, 1e-4);
  EXPECT_NEAR(s.x, 0.1494, 1e-4);
  // At 1/3 SLERP turns 40° about n; Euler angles give Rz(30°)·Rx(30°): 42.181° about (1, tan 15°, 1).
  const AxisAngle e = toAxisAngle(rotationAt(euler, 1.0 / 3));
  EXPECT_NEAR(e.angle / degree, 42.181, 1e-3);
  EXPECT_LT(glm::length(e.axis - glm::normalize(Vector3(1, std::tan(15 * degree), 1))), 1e-9);
  EXPECT_NEAR(toAxisAngle(rotationAt(slerp, 1.0 / 3)).angle / degree, 40.0, 1e-9);
  EXPECT_LT(glm::length(toAxisAngle(rotationAt(slerp, 1.0 / 3)).axis - n), 1e-9);
}

TEST(Interpolators, SquadThroughManyKeysPassesThroughThemAndIsUnit) {
  const Interpolator p = makeInterpolator(SquadOrientationInterpolator{
      {0, 0.3, 0.7, 1}, {{{0, 0, 1}, 0}, {{1, 0, 0}, 1}, {{0, 1, 0}, 2}, {{1, 1, 0}, 0.5}}});
  const Interpolator keys = makeInterpolator(
      OrientationInterpolator{{0, 0.3, 0.7, 1}, {{{0, 0, 1}, 0}, {{1, 0, 0}, 1}, {{0, 1, 0}, 2}, {{1, 1, 0}, 0.5}}});
  for (double t : {0.0, 0.3, 0.7, 1.0}) EXPECT_LT(angleBetween(rotationAt(p, t), rotationAt(keys, t)), 1e-12);
  for (double t = 0; t <= 1; t += 0.05) EXPECT_NEAR(glm::length(rotationAt(p, t)), 1.0, 1e-12);
}

TEST(Interpolators, MalformedKeysAreRefusedWithTheReason) {
  EXPECT_EQ(messageOf(ScalarInterpolator{{}, {}}), "arm: an interpolator needs at least one key");
  EXPECT_EQ(messageOf(ScalarInterpolator{{0, 1}, {1}}), "arm: 2 keys but 1 key values (one per key)");
  EXPECT_EQ(messageOf(ScalarInterpolator{{0, 1, 0.5}, {1, 2, 3}}),
            "arm: keys must not decrease: key 3 (0.500000) is less than the key before it (1.000000)");
  EXPECT_EQ(messageOf(ScalarInterpolator{{0, NAN}, {1, 2}}), "arm: key 2 is not a finite number");
  EXPECT_EQ(messageOf(ColourInterpolator{{0}, {{1.5, 0, 0}}}), "arm: colour components must be from 0 to 1");
  EXPECT_EQ(messageOf(OrientationInterpolator{{0}, {{{0, 0, 0}, 1}}}), "arm: a rotation key value has a zero axis");
  EXPECT_EQ(messageOf(SplinePositionInterpolator{{0, 1}, {{0, 0, 0}, {1, 1, 1}}, {{2, 0, 0}, {0, 0, 0}}}),
            "arm: tension, continuity and bias must be from -1 to 1");
  EXPECT_EQ(messageOf(SplinePositionInterpolator{{0, 1}, {{0, 0, 0}, {1, 1, 1}}, {{}}}),
            "arm: 2 keys but 1 tension/continuity/bias triples (none, or one per key)");
}
