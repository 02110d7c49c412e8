#pragma once
/// \file The registered generalized drawing primitives and structure elements: what a GDP's points
/// and data record mean, and the conic each describes. ISO 9592 leaves GDP identifiers to
/// registration and negative ones to implementations; these are the negative identifiers SunPHIGS
/// gives the same shapes (−2 circle, −3 circular arc, −4 circular arc close, −8 ellipse, −9
/// elliptical arc, −10 elliptical arc close), so programs written for it keep their numbers.
///
/// Every conic is c + cos t · u + sin t · v in modelling coordinates, for t from `start` over
/// `sweep` (radians, counter-clockwise from u towards v): the points go through the composite
/// transformation like any primitive's, so a circle under a scale is drawn as an ellipse.
#include <phigs/element.hpp>
#include <phigs/types.hpp>

#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace phigs {

/// A registered generalized structure element: its identifier and whether its effect depends on
/// the workstation (INQUIRE GENERALIZED STRUCTURE ELEMENT FACILITIES).
struct RegisteredGse {
  int identifier;
  bool workstationDependent;
};
/// The registered GSEs: none. A GSE element is stored, archived and traced, and traversal passes
/// over it, as ISO 9592 treats a GSE it does not support; a GSE earns a registration only by
/// doing something a structure needs.
std::span<const RegisteredGse> registeredGses() noexcept;

/// The attribute sets a GDP uses, as INQUIRE GENERALIZED DRAWING PRIMITIVE 3 reports them.
enum class GdpAttributeSet : int { Polyline = 0, Polymarker = 1, Text = 2, Interior = 3, Edge = 4 };

/// How a closed arc is closed (its data record's last value).
enum class GdpClosure : int { Pie = 0, Chord = 1 };

/// A registered GDP: its identifier, name, the number of points and data values it takes, and
/// whether it is an area (interior and edge attributes) or a curve (polyline attributes).
struct RegisteredGdp {
  int identifier;
  std::string_view name;
  std::size_t points;
  std::size_t data;
  bool area;
  std::span<const GdpAttributeSet> attributeSets() const noexcept;
};

/// Every registered GDP, in the order INQUIRE LIST OF AVAILABLE GDP 3 lists them.
std::span<const RegisteredGdp> registeredGdps() noexcept;
/// The registered GDP with this identifier, or nullptr.
const RegisteredGdp* registeredGdp(int identifier) noexcept;

/// The conic a registered GDP describes (see the file comment); an area when `area`, closed
/// through the centre (pie) or straight (chord) unless it is a full turn.
struct GdpConic {
  Point3 centre{0.0};
  Vector3 u{0.0}, v{0.0};
  double start = 0, sweep = 0;
  bool area = false;
  GdpClosure closure = GdpClosure::Pie;
  bool fullTurn() const noexcept;
};

/// The conic of a GDP element, or nothing when its identifier is not registered or its points
/// and data are not the registered form (wrong counts, a radius ≤ 0, coincident axes, an unknown
/// closure): the element is stored, and drawing ignores what it cannot interpret.
std::optional<GdpConic> gdpConic(const GeneralizedDrawingPrimitive3& e);
std::optional<GdpConic> gdpConic(const GeneralizedDrawingPrimitive& e);

/// The number of chords that keep the outline within `tolerance` of the conic when its largest
/// semi-axis is `radius` (same units: device pixels for a workstation), at least 4 a full turn
/// and at most 4096.
int gdpSegments(const GdpConic& c, double radius, double tolerance) noexcept;

/// The conic's outline with `segments` chords: segments + 1 points for an arc (the first and last
/// are its end points), `segments` points for a full turn, and the centre appended for a pie.
std::vector<Point3> gdpOutline(const GdpConic& c, int segments);

/// The conic's outline within a relative tolerance of its size (exporters and the spatial
/// search, which have no device).
std::vector<Point3> gdpOutline(const GdpConic& c);

}  // namespace phigs
