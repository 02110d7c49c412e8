#pragma once
/// \file Bundled attributes: the five bundle types, the tables a workstation keeps of them,
/// the predefined tables every workstation opens with, what values the workstations can draw
/// (the facilities), and the one function that resolves a primitive's attributes through its
/// aspect source flags (ISO 9592 §4.5.4).
#include <phigs/enumerations.hpp>
#include <phigs/traversal_attributes.hpp>

#include <map>

namespace phigs {

/// Pline_bundle: a polyline representation.
struct PolylineBundle {
  int linetype = 1;
  double linewidthScaleFactor = 1.0;
  int colourIndex = 1;
  bool operator==(const PolylineBundle&) const = default;
};
/// Pmarker_bundle: a polymarker representation.
struct PolymarkerBundle {
  int markerType = 3;
  double markerSizeScaleFactor = 1.0;
  int colourIndex = 1;
  bool operator==(const PolymarkerBundle&) const = default;
};
/// Ptext_bundle: a text representation.
struct TextBundle {
  int font = 1;
  TextPrecision precision = TextPrecision::String;
  double characterExpansionFactor = 1.0;
  double characterSpacing = 0.0;
  int colourIndex = 1;
  bool operator==(const TextBundle&) const = default;
};
/// Pint_bundle: an interior representation.
struct InteriorBundle {
  InteriorStyle style = InteriorStyle::Hollow;
  int styleIndex = 1;
  int colourIndex = 1;
  bool operator==(const InteriorBundle&) const = default;
};
/// Pedge_bundle: an edge representation.
struct EdgeBundle {
  EdgeFlag flag = EdgeFlag::Off;
  int edgetype = 1;
  double edgewidthScaleFactor = 1.0;
  int colourIndex = 1;
  bool operator==(const EdgeBundle&) const = default;
};

/// A workstation's five bundle tables, index → representation.
struct BundleTables {
  std::map<int, PolylineBundle> polyline;
  std::map<int, PolymarkerBundle> polymarker;
  std::map<int, TextBundle> text;
  std::map<int, InteriorBundle> interior;
  std::map<int, EdgeBundle> edge;
  bool operator==(const BundleTables&) const = default;
};

/// The bundle tables every workstation opens with (docs/vtk.md, "Bundles", shows them; a test
/// keeps that table true). Bundle 1 of each type holds the ISO initial individual values, so a
/// BUNDLED aspect with index 1 draws as the individual default does.
/// - polyline 1-4: linetype 1-4 (solid, dashed, dotted, dash-dotted) in colour 1-4; 5: solid,
///   linewidth 3, colour 5;
/// - polymarker 1-5: marker type 3, 2, 4, 5, 1 (asterisk, plus, circle, cross, dot) in colour 1-5;
/// - text 1-3: fonts 1-3 (sans, serif, monospace), STRING precision, in colour 1-3;
/// - interior 1: HOLLOW colour 1; 2, 3: SOLID colour 2, 3; 4: HATCH 1 colour 4; 5: PATTERN 1;
/// - edge 1: OFF; 2: ON, edgetype 1, colour 1; 3: ON, edgetype 2, edgewidth 2, colour 2.
const BundleTables& predefinedBundles();

/// The facilities of the core's workstation description (workstation_description.hpp), which a
/// workstation type may change: the values a SET ... REPRESENTATION accepts.
inline constexpr int linetypeCount = 4;    ///< 1 solid, 2 dashed, 3 dotted, 4 dash-dotted
inline constexpr int markerTypeCount = 5;  ///< 1 dot, 2 plus, 3 asterisk, 4 circle, 5 cross
inline constexpr int edgetypeCount = 4;    ///< as the linetypes
inline constexpr int textFontCount = 3;    ///< 1 sans, 2 serif, 3 monospace (every precision)
/// 1 horizontal, 2 vertical, 3 and 4 diagonal, 5 and 6 crossed (the VTK workstation's)
inline constexpr int hatchStyleCount = 6;
/// Entries each bundle table can hold (SET ... REPRESENTATION of a new index beyond: error 103).
inline constexpr std::size_t maxBundleEntries = 20;

/// The attributes a primitive is drawn with: each aspect whose flag is BUNDLED replaced by the
/// value of the bundle the current index selects in `tables` (an undefined index selects bundle
/// 1; a table without bundle 1 leaves the individual value). Everything else is `a`'s.
TraversalAttributes effectiveAttributes(const TraversalAttributes& a, const BundleTables& tables);
/// True if any aspect is BUNDLED (otherwise effectiveAttributes(a, t) == a, for every t).
bool anyBundled(const TraversalAttributes& a) noexcept;

}  // namespace phigs
