#pragma once
/// \file Triangles that fill a set of planar contours by a winding rule.
///
/// PHIGS fills FILL AREA and FILL AREA SET by the odd-even (parity) rule: a point is inside
/// when a ray from it crosses the boundary an odd number of times. A self-intersecting contour
/// (a bow tie, a pentagram) and crossing contours of a set are therefore legal, and the
/// tessellator has to add vertices where edges cross. Each added vertex is given as a weighted
/// sum of earlier vertices, so a caller that triangulated a projection of a 3D area can place
/// the new vertices on the area itself (the sum is affine, so it holds in any plane). GLU places
/// crossings in single precision: added vertices are exact to about 1e-7 of the area's size.
#include <phigs/matrix.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace phigs::geometry {

/// Which points a set of contours covers.
enum class WindingRule {
  OddEven,  ///< PHIGS fill areas: an odd number of boundary crossings
  NonZero,  ///< font outlines (TrueType, CFF): a non-zero winding number
};

/// A vertex the tessellator added where edges cross: the sum of weight[k] · vertex[from[k]]
/// over the four sources (weights sum to 1; unused sources have weight 0 and from 0). A source
/// is an input vertex or an earlier added vertex.
struct AddedVertex {
  std::array<std::int32_t, 4> from{};
  std::array<double, 4> weight{};
};

/// The result: triangles over the vertex numbering "input vertices in order, contour after
/// contour, then the added vertices".
struct Tessellation {
  std::size_t inputVertices = 0;        ///< how many vertices the contours had
  std::vector<Point2> points;           ///< all vertices: the input ones, then the added ones
  std::vector<AddedVertex> added;       ///< how each added vertex derives from earlier ones
  std::vector<std::int32_t> triangles;  ///< three indices into points per triangle
};

/// Tessellates `contours` (each implicitly closed; contours with fewer than 3 vertices add
/// nothing) filled by `rule`. Degenerate input (collinear, repeated or non-finite points)
/// gives fewer or no triangles, never an error.
Tessellation tessellate(const std::vector<std::vector<Point2>>& contours, WindingRule rule = WindingRule::OddEven);

/// Evaluates added vertices for values attached to the input vertices (3D positions of a
/// projected area, say): `values` holds one value per input vertex and receives one per added
/// vertex. T needs T + T and double · T.
template <class T>
void extendToAddedVertices(const Tessellation& t, std::vector<T>& values) {
  values.reserve(t.points.size());
  for (const AddedVertex& a : t.added) {
    T v = a.weight[0] * values[static_cast<std::size_t>(a.from[0])];
    for (std::size_t k = 1; k < 4; ++k)
      if (a.weight[k] != 0.0) v = v + a.weight[k] * values[static_cast<std::size_t>(a.from[k])];
    values.push_back(v);
  }
}

}  // namespace phigs::geometry
