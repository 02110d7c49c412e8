#pragma once
/// \file The traversal state list (ISO 9592 §4): what a primitive binds when it is traversed.
#include <phigs/element.hpp>
#include <phigs/matrix.hpp>
#include <phigs/name_set.hpp>

namespace phigs {

/// The traversal state list, with the ISO initial values. Every entry is inherited by an
/// executed structure and restored on return; the modelling transformations are the special
/// case: the child starts with G = C (the parent's composite) and L = I.
struct TraversalState {
  Matrix4 local{1.0};      ///< L, the local modelling transformation
  Matrix4 global{1.0};     ///< G, the global modelling transformation
  Matrix4 composite{1.0};  ///< C = G·L, kept up to date with every change of G or L

  int polylineColourIndex = 1;
  int linetype = 1;
  double linewidthScaleFactor = 1.0;
  int polymarkerColourIndex = 1;
  int markerType = 3;  ///< asterisk
  double markerSizeScaleFactor = 1.0;
  int interiorColourIndex = 1;
  InteriorStyle interiorStyle = InteriorStyle::Hollow;
  int edgeColourIndex = 1;
  EdgeFlag edgeFlag = EdgeFlag::Off;
  int edgetype = 1;
  double edgewidthScaleFactor = 1.0;
  int textColourIndex = 1;
  double characterHeight = 0.01;
  Vector2 characterUpVector{0.0, 1.0};
  TextPath textPath = TextPath::Right;

  NameSet nameSet;
  int pickIdentifier = 0;
  int viewIndex = 0;

  bool operator==(const TraversalState&) const = default;
};

} // namespace phigs
