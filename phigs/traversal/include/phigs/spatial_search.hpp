#pragma once
/// \file INCREMENTAL SPATIAL SEARCH (3) (ISO 9592 §4.4.9): the next output primitive, after a
/// start path in traversal order, within a distance of a reference point in world coordinates.
#include <phigs/name_set.hpp>
#include <phigs/phigs.hpp>

#include <vector>

namespace phigs {

/// The search's arguments (ISO's names in the comments).
struct SpatialSearch {
  Point3 reference{0.0};  ///< search reference point, WC
  double distance = 0.0;  ///< search distance, WC
  /// Starting path: the search begins at the element after its last element; the first
  /// structure is the root of the traversal; (s, 0) as the last reference starts at s's first
  /// element. The previous result is the next start (hence "incremental").
  Path startPath;
  /// Modelling clip flag: CLIP considers only the parts of primitives inside the modelling
  /// clipping volume of those traversed with the indicator CLIP.
  ClippingIndicator modellingClipping = ClippingIndicator::NoClip;
  /// Search ceiling, 1-based index into the start path: the search ends with the structure at
  /// that level (1: the whole root).
  int ceiling = 1;
  /// A primitive is found only if its name set is eligible under every normal filter and
  /// under no inverted filter.
  std::vector<Filter> normal, inverted;
};

/// INCREMENTAL SPATIAL SEARCH 3: the found path (root first, the primitive last), empty when
/// nothing is found. Errors (nothing searched): 203 the start path is not a path in the store
/// (a structure that does not exist, an element number out of range, or a reference above the
/// last that is not an EXECUTE of the next structure), 204 ceiling outside [1, path length].
///
/// The distance from the reference point to a primitive, in WC after the composite transformation:
/// polymarkers — the nearest marker position; polylines — the nearest point of a segment; fill
/// areas (sets) — the nearest point of the area (odd-even interior in its plane, else its
/// boundary); text and annotation text — the text position (the annotation reference point).
Inquiry<Path> incrementalSpatialSearch3(const StructureStore& store, const SpatialSearch& search);
/// INCREMENTAL SPATIAL SEARCH (2D): the same with the reference point (x, y, 0).
Inquiry<Path> incrementalSpatialSearch(const StructureStore& store, const Point2& reference, SpatialSearch search);

}  // namespace phigs
