// Hatch lines (scanline odd-even clipping) and the cutting of triangles into pattern cells,
// checked against the odd-even rule by its definition (odd_even_oracle.hpp).
#include <phigs/geometry/hatch.hpp>
#include <phigs/geometry/tessellation.hpp>

#include "odd_even_oracle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

using phigs::Point2;
using phigs::geometry::Box2;
using phigs::geometry::clipTriangleToGrid;
using phigs::geometry::gridCellsCovered;
using phigs::geometry::GridPiece;
using phigs::geometry::HatchLines;
using phigs::geometry::hatchSegments;
using phigs::geometry::Segment2;
using phigs::testing::insideOddEven;
using phigs::testing::pentagram;
using Contours = std::vector<std::vector<Point2>>;

const Box2 everywhere{Point2(-1e6, -1e6), Point2(1e6, 1e6)};

/// Walks every line of the family across the contours' extent and checks, at sample points
/// away from crossings, that a point is on a hatch segment exactly when the oracle says it is
/// inside. Returns the number of sample points checked inside.
int checkAgainstOracle(const Contours& contours, const HatchLines& family) {
  const std::vector<Segment2> segments = hatchSegments(contours, family, everywhere);
  const double c = std::cos(family.angle), s = std::sin(family.angle);
  double reach = 0;
  for (const auto& contour : contours)
    for (const Point2& p : contour) reach = std::max(reach, std::hypot(p.x, p.y));
  int inside = 0;
  for (double k = std::ceil(-reach / family.spacing); k * family.spacing <= reach; ++k) {
    const double v = k * family.spacing;
    for (double u = -reach; u <= reach; u += family.spacing / 7.3) {
      const Point2 p(c * u - s * v, s * u + c * v);
      bool onSegment = false, nearEnd = false;
      for (const Segment2& seg : segments) {
        const Point2 d = seg.b - seg.a;
        const double len = std::hypot(d.x, d.y);
        const double along = ((p - seg.a).x * d.x + (p - seg.a).y * d.y) / len;
        const double across = std::abs((p - seg.a).x * d.y - (p - seg.a).y * d.x) / len;
        if (across > 1e-6) continue;
        if (std::abs(along) < 1e-6 || std::abs(along - len) < 1e-6) nearEnd = true;
        if (along > 0 && along < len) onSegment = true;
      }
      if (nearEnd) continue;
      // The oracle's ray is horizontal: nudge off the line so that vertices on it do not count
      // twice there (hatch lines through a vertex are the scanline rule's business).
      const bool in = insideOddEven(contours, p + Point2(0, 1e-9));
      EXPECT_EQ(onSegment, in) << "at (" << p.x << ", " << p.y << ") angle " << family.angle;
      inside += in;
    }
  }
  return inside;
}

TEST(HatchSegments, SquareHasOneSegmentPerLineAtTheSpacing) {
  const Contours square{{{0, 0}, {100, 0}, {100, 100}, {0, 100}}};
  const auto segments = hatchSegments(square, {0.0, 10.0}, everywhere);
  // Lines y = 0, 10, ..., 90: y = 100 meets the top edge's ends only, which the half-open rule
  // counts for neither edge.
  ASSERT_EQ(segments.size(), 10u);
  for (std::size_t i = 0; i < segments.size(); ++i) {
    EXPECT_DOUBLE_EQ(segments[i].a.y, 10.0 * static_cast<double>(i));
    EXPECT_DOUBLE_EQ(segments[i].b.y, 10.0 * static_cast<double>(i));
    EXPECT_DOUBLE_EQ(segments[i].a.x, 0.0);
    EXPECT_DOUBLE_EQ(segments[i].b.x, 100.0);
  }
}

TEST(HatchSegments, DiagonalLinesAreSpacingApartAndAtTheAngle) {
  const Contours square{{{0, 0}, {100, 0}, {100, 100}, {0, 100}}};
  const double angle = std::numbers::pi / 4;
  const auto segments = hatchSegments(square, {angle, 10.0}, everywhere);
  ASSERT_GT(segments.size(), 10u);
  std::vector<double> offsets;
  for (const Segment2& seg : segments) {
    const Point2 d = seg.b - seg.a;
    EXPECT_NEAR(std::atan2(d.y, d.x), angle, 1e-12);
    offsets.push_back(-std::sin(angle) * seg.a.x + std::cos(angle) * seg.a.y);  // distance across the family
  }
  std::sort(offsets.begin(), offsets.end());
  for (std::size_t i = 1; i < offsets.size(); ++i) EXPECT_NEAR(offsets[i] - offsets[i - 1], 10.0, 1e-9);
  // The diagonal through the origin spans the square corner to corner.
  EXPECT_NEAR(offsets[offsets.size() / 2], 0.0, 1e-9);
}

TEST(HatchSegments, PentagramCentreIsNotHatchedByTheOddEvenRule) {
  const Contours star{pentagram(0, 0, 100)};
  for (double angle : {0.0, std::numbers::pi / 2, std::numbers::pi / 4, -std::numbers::pi / 4, 0.3})
    EXPECT_GT(checkAgainstOracle(star, {angle, 7.0}), 50);
  // The line through the centre has two pieces, one each side of the empty pentagon.
  const auto segments = hatchSegments(star, {0.0, 1000.0}, everywhere);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_LT(segments[0].b.x, -10.0);
  EXPECT_GT(segments[1].a.x, 10.0);
}

TEST(HatchSegments, HoleOfAFillAreaSetIsLeftOpen) {
  const Contours holed{{{-50, -50}, {50, -50}, {50, 50}, {-50, 50}}, {{-20, -20}, {20, -20}, {20, 20}, {-20, 20}}};
  for (double angle : {0.0, std::numbers::pi / 2, std::numbers::pi / 4, 1.1})
    EXPECT_GT(checkAgainstOracle(holed, {angle, 6.0}), 50);
  const auto segments = hatchSegments(holed, {0.0, 100.0}, everywhere);  // the line y = 0 only
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_DOUBLE_EQ(segments[0].b.x, -20.0);
  EXPECT_DOUBLE_EQ(segments[1].a.x, 20.0);
}

TEST(HatchSegments, BowTieLobesAreHatchedAndTheirOutsideIsNot) {
  // Off the origin, so that no line of a family (one passes through the origin) runs along a
  // diagonal edge, where a sample point would lie on the boundary.
  const Contours bowTie{{{-49.7, -49.9}, {50.3, 50.1}, {50.3, -49.9}, {-49.7, 50.1}}};
  for (double angle : {0.0, std::numbers::pi / 2, std::numbers::pi / 4, -std::numbers::pi / 4})
    EXPECT_GT(checkAgainstOracle(bowTie, {angle, 5.0}), 20);
}

TEST(HatchSegments, OnlyLinesMeetingTheWindowAreCut) {
  const Contours huge{{{-1e9, -1e9}, {1e9, -1e9}, {1e9, 1e9}, {-1e9, 1e9}}};
  const auto segments = hatchSegments(huge, {0.0, 8.0}, Box2{Point2(0, 0), Point2(640, 480)});
  EXPECT_EQ(segments.size(), 61u);  // y = 0, 8, ..., 480
}

TEST(HatchSegments, NonPositiveSpacingGivesNothing) {
  const Contours square{{{0, 0}, {100, 0}, {100, 100}, {0, 100}}};
  EXPECT_TRUE(hatchSegments(square, {0.0, 0.0}, everywhere).empty());
  EXPECT_TRUE(hatchSegments(square, {0.0, -1.0}, everywhere).empty());
  EXPECT_TRUE(hatchSegments(square, {0.0, NAN}, everywhere).empty());
}

double area(const std::vector<Point2>& p) {
  double a = 0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += p[j].x * p[i].y - p[i].x * p[j].y;
  return std::abs(a) / 2;
}

TEST(ClipTriangleToGrid, PiecesLieInTheirCellsAndSumToTheTriangle) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-5.0, 5.0);
  for (int n = 0; n < 500; ++n) {
    const std::array<Point2, 3> t{Point2(coordinate(random), coordinate(random)),
                                  Point2(coordinate(random), coordinate(random)),
                                  Point2(coordinate(random), coordinate(random))};
    std::vector<GridPiece> pieces;
    clipTriangleToGrid(t, pieces);
    double sum = 0;
    for (const GridPiece& piece : pieces) {
      ASSERT_GE(piece.polygon.size(), 3u);
      EXPECT_LE(piece.polygon.size(), 7u);
      for (const Point2& q : piece.polygon) {
        EXPECT_GE(q.x, static_cast<double>(piece.column) - 1e-9);
        EXPECT_LE(q.x, static_cast<double>(piece.column + 1) + 1e-9);
        EXPECT_GE(q.y, static_cast<double>(piece.row) - 1e-9);
        EXPECT_LE(q.y, static_cast<double>(piece.row + 1) + 1e-9);
      }
      sum += area(piece.polygon);
    }
    EXPECT_NEAR(sum, area({t.begin(), t.end()}), 1e-9 * std::max(1.0, area({t.begin(), t.end()})));
    EXPECT_LE(static_cast<double>(pieces.size()), gridCellsCovered(t));
  }
}

TEST(ClipTriangleToGrid, CellsOfAPolygonsTrianglesSumToThePolygonArea) {
  // A square with a square hole, 0.37 grid units per unit: 10000 - 1600 whatever the cells.
  const Contours holed{{{-50, -50}, {50, -50}, {50, 50}, {-50, 50}}, {{-20, -20}, {20, -20}, {20, 20}, {-20, 20}}};
  for (const Contours* contours : {&holed}) {
    const auto t = phigs::geometry::tessellate(*contours);
    double sum = 0;
    std::vector<GridPiece> pieces;
    for (std::size_t i = 0; i + 2 < t.triangles.size(); i += 3) {
      std::array<Point2, 3> tri;
      for (std::size_t k = 0; k < 3; ++k) tri[k] = t.points[static_cast<std::size_t>(t.triangles[i + k])] * 0.37;
      clipTriangleToGrid(tri, pieces);
    }
    for (const GridPiece& piece : pieces) sum += area(piece.polygon) / (0.37 * 0.37);
    EXPECT_NEAR(sum, 10000.0 - 1600.0, 1e-6);
  }
  // The pentagram's five points: its odd-even area, sampled on a fine lattice by the oracle.
  const Contours star{pentagram(0, 0, 10)};
  const auto t = phigs::geometry::tessellate(star);
  std::vector<GridPiece> pieces;
  for (std::size_t i = 0; i + 2 < t.triangles.size(); i += 3)
    clipTriangleToGrid(
        {t.points[static_cast<std::size_t>(t.triangles[i])], t.points[static_cast<std::size_t>(t.triangles[i + 1])],
         t.points[static_cast<std::size_t>(t.triangles[i + 2])]},
        pieces);
  double sum = 0;
  for (const GridPiece& piece : pieces) sum += area(piece.polygon);
  int in = 0;
  const double step = 0.02;
  for (double x = -10; x < 10; x += step)
    for (double y = -10; y < 10; y += step) in += insideOddEven(star, Point2(x + step / 2, y + step / 2));
  EXPECT_NEAR(sum, in * step * step, 0.5);  // the lattice estimate's error, about the boundary's length · step
  EXPECT_GT(pieces.size(), 20u);
}

TEST(ClipTriangleToGrid, DegenerateAndNonFiniteTrianglesGiveNothing) {
  std::vector<GridPiece> pieces;
  clipTriangleToGrid({Point2(0, 0), Point2(1, 1), Point2(2, 2)}, pieces);
  clipTriangleToGrid({Point2(0, 0), Point2(NAN, 1), Point2(2, 0)}, pieces);
  EXPECT_TRUE(pieces.empty());
  EXPECT_TRUE(std::isinf(gridCellsCovered({Point2(0, 0), Point2(INFINITY, 1), Point2(2, 0)})));
}

}  // namespace

TEST(HatchSegments, AFamilyOfMoreThanTheMaximumLinesGivesNothingInsteadOfLoopingOn) {
  const Contours square{{{0, 0}, {100, 0}, {100, 100}, {0, 100}}};
  EXPECT_TRUE(hatchSegments(square, {0.0, 1e-300}, everywhere).empty());  // 10^302 lines
  EXPECT_TRUE(hatchSegments(square, {0.0, 100.0 / 2e6}, everywhere).empty());
  EXPECT_EQ(hatchSegments(square, {0.0, 100.0 / 1000}, everywhere).size(), 1000u);
  // Far from the origin the line numbers exceed 2^52, where ++k would not move.
  const Contours far{{{0, 1e20}, {100, 1e20}, {100, 1e20 + 1e6}, {0, 1e20 + 1e6}}};
  EXPECT_TRUE(hatchSegments(far, {0.0, 1.0}, Box2{Point2(-1e30, -1e30), Point2(1e30, 1e30)}).empty());
}

TEST(ClipTriangleToGrid, ATriangleFarOutIsNotCutAndCountsInfinitelyManyCells) {
  // At 2e300 a unit step does not change a double: cutting would never end.
  const std::array<Point2, 3> far{Point2(2e300, 0), Point2(2e300, 1), Point2(2e300 + 1, 0)};
  EXPECT_TRUE(std::isinf(gridCellsCovered(far)));
  std::vector<GridPiece> pieces;
  clipTriangleToGrid(far, pieces);
  EXPECT_TRUE(pieces.empty());
  const std::array<Point2, 3> edge{Point2(1e9 - 1, 0), Point2(1e9, 0), Point2(1e9, 1)};
  EXPECT_EQ(gridCellsCovered(edge), 4.0);  // floor(1e9) - floor(1e9 - 1) + 1 = 2 by 2
}
