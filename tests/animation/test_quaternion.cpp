// Quaternions for orientation keys: SLERP along the shorter arc at constant speed, squad, and
// the conversions, checked against the oracles of the lecture notes' rotation examples.
#include <phigs/animation/quaternion.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace phigs;
using namespace phigs::animation;

namespace {
constexpr double pi = std::numbers::pi;
const Vector3 n111 = glm::normalize(Vector3(1, 1, 1));

void expectNear(const Quaternion& a, const Quaternion& b, double eps = 1e-12) {
  EXPECT_LT(angleBetween(a, b), eps) << "(" << a.w << "; " << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.w
                                     << "; " << b.x << ", " << b.y << ", " << b.z << ")";
}
}  // namespace

TEST(Quaternion, NinetyAboutZThenNinetyAboutYIsOneHundredTwentyAboutOneOneOne) {
  // Ry(90°)·Rz(90°) maps x → y → z → x.
  const Quaternion q = fromAxisAngle({{0, 1, 0}, pi / 2}) * fromAxisAngle({{0, 0, 1}, pi / 2});
  const AxisAngle r = toAxisAngle(q);
  EXPECT_NEAR(r.angle, 2 * pi / 3, 1e-12);
  EXPECT_LT(glm::length(r.axis - n111), 1e-12);
  const Matrix4 m = rotationMatrix(q);
  const glm::dvec4 x = m * glm::dvec4(1, 0, 0, 0);
  EXPECT_NEAR(x.y, 1, 1e-12);
  expectNear(fromRotationMatrix(m), q);
}

TEST(Quaternion, MatrixRoundTripHoldsForEveryAngleIncludingHalfTurns) {
  for (const double angle : {0.0, 0.3, pi / 2, 2.0, pi - 1e-9, pi})
    for (const Vector3& axis : {Vector3(1, 0, 0), Vector3(0, 1, 0), Vector3(0, 0, 1), n111, Vector3(-0.3, 0.5, 0.8)}) {
      const Quaternion q = fromAxisAngle({axis, angle});
      expectNear(fromRotationMatrix(rotationMatrix(q)), q, 1e-7);
    }
}

TEST(Quaternion, SlerpTakesTheShorterArcWhicheverSignTheKeyHas) {
  const Quaternion a = fromAxisAngle({{0, 0, 1}, 0.0});
  const Quaternion b = fromAxisAngle({{0, 0, 1}, 2 * pi / 3});
  const Quaternion half = fromAxisAngle({{0, 0, 1}, pi / 3});
  expectNear(slerp(a, b, 0.5), half);
  expectNear(slerp(a, -b, 0.5), half);  // −b is the same rotation; glm::mix would go the long way
  EXPECT_NEAR(toAxisAngle(slerp(a, -b, 0.5)).angle, pi / 3, 1e-12);
}

TEST(Quaternion, SlerpMovesAtConstantAngularSpeedAndStaysUnit) {
  const Quaternion a = fromAxisAngle({{1, 0, 0}, 0.2});
  const Quaternion b = fromAxisAngle({n111, 2.5});
  const double total = angleBetween(a, b);
  for (double u = 0; u <= 1.0; u += 0.125) {
    const Quaternion q = slerp(a, b, u);
    EXPECT_NEAR(glm::length(q), 1.0, 1e-14);
    EXPECT_NEAR(angleBetween(a, q), u * total, 1e-12);
  }
  expectNear(slerp(a, a, 0.5), a);  // equal keys: the lerp fallback, no 0/0
}

TEST(Quaternion, SquadThroughKeysEquallySpacedAboutOneAxisIsSlerp) {
  // Shoemake's inner points of symmetric neighbours are the keys themselves (GLM 0.9.9.8's
  // intermediate() returns a zero quaternion here).
  const Quaternion q0 = fromAxisAngle({n111, 0.0}), q1 = fromAxisAngle({n111, 1.0}), q2 = fromAxisAngle({n111, 2.0});
  const Quaternion s1 = squadInner(q0, q1, q2);
  EXPECT_NEAR(glm::length(s1), 1.0, 1e-14);
  expectNear(s1, q1);
  for (double h : {0.25, 0.5, 0.75})
    expectNear(squad(q1, q2, s1, squadInner(q1, q2, fromAxisAngle({n111, 3.0})), h), slerp(q1, q2, h));
}
