#pragma once
/// \file Hatch lines and pattern cells: the parts of an odd-even area that interior styles
/// HATCH and PATTERN draw.
///
/// Hatch lines are cut by the scanline form of the odd-even rule: every line of the family
/// meets the edges of all contours at crossings (an edge counts where one end lies on or below
/// the line and the other above it, the half-open rule, so a vertex on the line is counted once
/// and a horizontal edge never), the crossings are sorted along the line and paired, first with
/// second, third with fourth. Holes, self-intersections and the contours of a FILL AREA SET
/// need nothing more.
#include <phigs/matrix.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace phigs::geometry {

/// A straight piece of a line.
struct Segment2 {
  Point2 a, b;
};

/// A family of parallel lines: direction `angle` (radians, from the x axis), `spacing` apart,
/// one of them through the origin (so abutting areas hatch seamlessly).
struct HatchLines {
  double angle = 0;
  double spacing = 1;
};

/// An axis-aligned box.
struct Box2 {
  Point2 min, max;
};

/// The most lines of one family hatchSegments cuts: a family that would need more gives none.
inline constexpr double maxHatchFamilyLines = 1e6;

/// The pieces of the lines of `family` inside `contours` by the odd-even rule. Only lines that
/// meet `window` are cut (the rest could not be seen), so the work is bounded by the window's
/// size over the spacing, whatever the area's; the pieces themselves are not clipped to it.
/// A spacing that is not positive and finite, or one that would make more than
/// maxHatchFamilyLines lines, gives nothing.
std::vector<Segment2> hatchSegments(const std::vector<std::vector<Point2>>& contours, const HatchLines& family,
                                    const Box2& window);

/// A convex piece of a triangle inside one cell [column, column + 1) × [row, row + 1) of the
/// unit grid.
struct GridPiece {
  std::int64_t column = 0, row = 0;
  std::vector<Point2> polygon;  ///< counter-clockwise if the triangle is; 3 to 7 vertices
};

/// Grid coordinates beyond this magnitude are not cut (cells there are too far out to be
/// counted one by one); gridCellsCovered reports infinitely many cells for such a triangle.
inline constexpr double maxGridCoordinate = 1e9;

/// How many cells of the unit grid the bounding box of a triangle covers: an upper bound of the
/// pieces clipTriangleToGrid makes (for capping the work before doing it); infinite when a
/// coordinate is not finite or beyond maxGridCoordinate.
double gridCellsCovered(const std::array<Point2, 3>& triangle);

/// Cuts a triangle (in grid coordinates) into its pieces in each unit cell it meets, by
/// Sutherland–Hodgman against the cell's four edges; pieces of no area are dropped. Appends to
/// `out`. The pieces' areas sum to the triangle's.
void clipTriangleToGrid(const std::array<Point2, 3>& triangle, std::vector<GridPiece>& out);

}  // namespace phigs::geometry
