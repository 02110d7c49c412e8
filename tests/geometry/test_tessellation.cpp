#include <phigs/geometry/tessellation.hpp>

#include "odd_even_oracle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

using phigs::Point2;
using phigs::Point3;
using phigs::geometry::tessellate;
using phigs::geometry::Tessellation;
using phigs::geometry::WindingRule;
using phigs::testing::insideOddEven;
using phigs::testing::pentagram;
using Contours = std::vector<std::vector<Point2>>;

double area(const Tessellation& t) {
  double a = 0;
  for (std::size_t i = 0; i + 2 < t.triangles.size(); i += 3) {
    const Point2 p = t.points[t.triangles[i]], q = t.points[t.triangles[i + 1]], r = t.points[t.triangles[i + 2]];
    a += std::abs((q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y)) / 2;
  }
  return a;
}

/// How many triangles cover p (a tessellation never overlaps itself: 0 or 1).
int cover(const Tessellation& t, Point2 p) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < t.triangles.size(); i += 3) {
    const Point2 a = t.points[t.triangles[i]], b = t.points[t.triangles[i + 1]], c = t.points[t.triangles[i + 2]];
    const auto side = [&](Point2 u, Point2 v) { return (v.x - u.x) * (p.y - u.y) - (p.x - u.x) * (v.y - u.y); };
    const double s1 = side(a, b), s2 = side(b, c), s3 = side(c, a);
    if ((s1 > 0 && s2 > 0 && s3 > 0) || (s1 < 0 && s2 < 0 && s3 < 0)) ++n;
  }
  return n;
}

/// Samples points and compares coverage with the parity rule.
void expectParityFill(const Contours& contours, double lo, double hi) {
  const Tessellation t = tessellate(contours);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(lo, hi);
  for (int k = 0; k < 2000; ++k) {
    const Point2 p(u(random), u(random));
    EXPECT_EQ(cover(t, p), insideOddEven(contours, p) ? 1 : 0) << "at " << p.x << ", " << p.y;
  }
}

TEST(Tessellation, BowTieFillsBothLoopsAndAddsTheCrossing) {
  const Contours bowTie{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}};
  const Tessellation t = tessellate(bowTie);
  EXPECT_NEAR(area(t), 2.0, 1e-12);  // two triangles of area 1, not the square
  ASSERT_EQ(t.added.size(), 1u);
  EXPECT_NEAR(t.points[4].x, 1.0, 1e-12);
  EXPECT_NEAR(t.points[4].y, 1.0, 1e-12);
  expectParityFill(bowTie, -0.5, 2.5);
}

TEST(Tessellation, PentagramLeavesItsCentreEmptyByOddEvenAndFillsItByNonZero) {
  const Contours star{pentagram(0.0, 0.0, 1.0)};
  // The inner pentagon's circumradius is r·cos(72°)/cos(36°); its area (5/2)·R²·sin 72°.
  const double inner = std::cos(2 * std::numbers::pi / 5) / std::cos(std::numbers::pi / 5);
  const double pentagon = 2.5 * inner * inner * std::sin(2 * std::numbers::pi / 5);
  const double oddEven = area(tessellate(star, WindingRule::OddEven));
  const double nonZero = area(tessellate(star, WindingRule::NonZero));
  EXPECT_NEAR(nonZero - oddEven, pentagon, 1e-6);  // GLU places crossings in single precision
  EXPECT_EQ(cover(tessellate(star), {0.0, 0.0}), 0);
  EXPECT_EQ(cover(tessellate(star, WindingRule::NonZero), {0.0, 0.0}), 1);
  expectParityFill(star, -1.1, 1.1);
}

TEST(Tessellation, InnerContourIsAHoleWhateverItsWinding) {
  const std::vector<Point2> outer{{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  const std::vector<Point2> sameWay{{1, 1}, {3, 1}, {3, 3}, {1, 3}};
  const std::vector<Point2> otherWay{{1, 1}, {1, 3}, {3, 3}, {3, 1}};
  EXPECT_NEAR(area(tessellate({outer, sameWay})), 12.0, 1e-12);
  EXPECT_NEAR(area(tessellate({outer, otherWay})), 12.0, 1e-12);
  // An island in the hole is filled again (depth 2).
  const std::vector<Point2> island{{1.5, 1.5}, {2.5, 1.5}, {2.5, 2.5}, {1.5, 2.5}};
  EXPECT_NEAR(area(tessellate({outer, sameWay, island})), 13.0, 1e-12);
  expectParityFill({outer, otherWay, island}, -0.5, 4.5);
}

TEST(Tessellation, CrossingContoursLeaveTheirOverlapEmpty) {
  const Contours two{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}};
  EXPECT_NEAR(area(tessellate(two)), 6.0, 1e-12);  // union 7 minus the overlap 1
  EXPECT_NEAR(area(tessellate(two, WindingRule::NonZero)), 7.0, 1e-12);
  expectParityFill(two, -0.5, 3.5);
}

TEST(Tessellation, RandomSelfIntersectingPolygonsFollowTheParityRule) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int n = 3; n < 12; ++n) {
    Contours c(1);
    for (int k = 0; k < n; ++k) c[0].emplace_back(u(random), u(random));
    expectParityFill(c, -0.5, 10.5);
  }
}

TEST(Tessellation, AddedVerticesCarryValuesAttachedToTheInput) {
  const Contours bowTie{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}};
  const Tessellation t = tessellate(bowTie);
  // A 3D area z = 2x + 3y, triangulated in its xy projection: added vertices lie on it.
  std::vector<Point3> lifted;
  for (const Point2& p : bowTie[0]) lifted.emplace_back(p.x, p.y, 2 * p.x + 3 * p.y);
  phigs::geometry::extendToAddedVertices(t, lifted);
  ASSERT_EQ(lifted.size(), t.points.size());
  for (std::size_t i = 0; i < lifted.size(); ++i) {
    EXPECT_NEAR(lifted[i].x, t.points[i].x, 1e-6);
    EXPECT_NEAR(lifted[i].y, t.points[i].y, 1e-6);
    EXPECT_NEAR(lifted[i].z, 2 * t.points[i].x + 3 * t.points[i].y, 1e-5);
  }
}

TEST(Tessellation, PentagramsAtCommonAnglesKeepEveryCrossing) {
  // Squashed or not, mirrored or not, turned by multiples of 15°, 18° or 90°: an edge parallel
  // to GLU's sweep line with crossings on it lost two of its five crossings in about 4 % of
  // these when the contours went to GLU as given.
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int wrong = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const double step = std::numbers::pi / (trial % 3 == 0 ? 12 : trial % 3 == 1 ? 10 : 2);
    const double turn = step * std::floor(u(random) * 24);
    const bool mirror = u(random) < 0.5;
    const double cx = u(random) * 10 - 5, cy = u(random) * 10 - 5, r = 0.01 + u(random) * 3;
    const double squash = trial % 2 ? 1.0 : 0.2 + 0.8 * u(random);
    Contours star(1);
    for (int k = 0; k < 5; ++k) {
      const double a = std::numbers::pi / 2 + k * 0.8 * std::numbers::pi;
      const double x = r * std::cos(a), y = r * std::sin(a) * squash;
      const double tx = x * std::cos(turn) - y * std::sin(turn), ty = x * std::sin(turn) + y * std::cos(turn);
      star[0].emplace_back(cx + (mirror ? -tx : tx), cy + ty);
    }
    const Tessellation t = tessellate(star);
    wrong += t.added.size() != 5 || t.triangles.size() != 15;
    if (trial % 400 == 0) expectParityFill(star, std::min(cx, cy) - r, std::max(cx, cy) + r);
  }
  EXPECT_EQ(wrong, 0);
}

TEST(Tessellation, AddedVerticesWeighTheFirstInputVertexToo) {
  // Away from the origin, so that a crossing which forgot input vertex 0 (as GLU's null
  // "unused source" would, if vertex 0 were passed as a null pointer) lands elsewhere.
  const Contours bowTie{{{5, 5}, {7, 7}, {7, 5}, {5, 7}}};
  const Tessellation t = tessellate(bowTie);
  ASSERT_EQ(t.added.size(), 1u);
  double sum = 0;
  for (double w : t.added[0].weight) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-6);
  std::vector<Point2> values(bowTie[0]);
  phigs::geometry::extendToAddedVertices(t, values);
  EXPECT_NEAR(values[4].x, 6.0, 1e-6);
  EXPECT_NEAR(values[4].y, 6.0, 1e-6);
}

TEST(Tessellation, DegenerateInputGivesNoTrianglesAndNoError) {
  EXPECT_TRUE(tessellate({}).triangles.empty());
  EXPECT_TRUE(tessellate({{{0, 0}, {1, 1}}}).triangles.empty());                  // two points
  EXPECT_TRUE(tessellate({{{0, 0}, {1, 1}, {2, 2}, {3, 3}}}).triangles.empty());  // collinear
  EXPECT_TRUE(tessellate({{{0, 0}, {0, 0}, {0, 0}}}).triangles.empty());          // one point
  const double nan = std::nan("");
  const Contours withNaN{{{0, 0}, {nan, 1}, {1, 1}}, {{0, 0}, {1, 0}, {1, 1}}};
  const Tessellation t = tessellate(withNaN);
  EXPECT_EQ(t.inputVertices, 6u);
  EXPECT_NEAR(area(t), 0.5, 1e-12);  // the contour with NaN is left out, the other filled
  for (std::int32_t i : t.triangles) EXPECT_GE(i, 3);
  EXPECT_TRUE(tessellate({{{0, 0}, {1e200, 0}, {0, 1}}}).triangles.empty());
}

}  // namespace
