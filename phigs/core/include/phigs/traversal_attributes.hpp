#pragma once
/// \file The attributes of the traversal state list (ISO 9592 §4): the entries attribute
/// elements set, which element descriptions name (`entries`).
#include <phigs/enumerations.hpp>
#include <phigs/matrix.hpp>
#include <phigs/name_set.hpp>

#include <array>

namespace phigs {

/// Every entry of the traversal state list except the modelling transformations, with the ISO
/// initial values. All are inherited by an executed structure and restored on return.
struct TraversalAttributes {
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
  int textFont = 1;
  TextPrecision textPrecision = TextPrecision::String;
  double characterExpansionFactor = 1.0;
  double characterSpacing = 0.0;
  TextAlignment textAlignment;
  double annotationCharacterHeight = 0.01;  ///< NPC
  Vector2 annotationCharacterUpVector{0.0, 1.0};
  TextPath annotationTextPath = TextPath::Right;
  TextAlignment annotationTextAlignment;
  int annotationStyle = 1;     ///< 1 unconnected, 2 lead line
  int interiorStyleIndex = 1;  ///< hatch style (HATCH) or pattern index (PATTERN)
  Vector2 patternSize{1.0, 1.0};
  Point3 patternReferencePoint{0.0};
  std::array<Vector3, 2> patternReferenceVectors{Vector3(1, 0, 0), Vector3(0, 1, 0)};

  /// The modelling clipping volume itself depends on C when it was set: TraversalState holds it.
  ClippingIndicator modellingClippingIndicator = ClippingIndicator::NoClip;
  // Bundles (appended with SET ... INDEX and SET INDIVIDUAL ASF): which workstation bundle each
  // primitive class uses, and for each Aspect whether it comes from there (BUNDLED) or from
  // the individual entry above (INDIVIDUAL, the ISO initial value).
  int polylineIndex = 1;
  int polymarkerIndex = 1;
  int textIndex = 1;
  int interiorIndex = 1;
  int edgeIndex = 1;
  std::array<AspectSourceFlag, aspectCount> aspectSourceFlags = allIndividual();

  NameSet nameSet;
  int pickIdentifier = 0;
  int viewIndex = 0;
  /// SET HLHSR IDENTIFIER (0: PHIGS_HLHSR_ID_OFF, the ISO initial value).
  int hlhsrIdentifier = 0;

  bool operator==(const TraversalAttributes&) const = default;

  /// The flag of one aspect.
  AspectSourceFlag flag(Aspect a) const noexcept { return aspectSourceFlags[static_cast<std::size_t>(a)]; }
  static constexpr std::array<AspectSourceFlag, aspectCount> allIndividual() {
    std::array<AspectSourceFlag, aspectCount> flags{};
    flags.fill(AspectSourceFlag::Individual);
    return flags;
  }
};

}  // namespace phigs
