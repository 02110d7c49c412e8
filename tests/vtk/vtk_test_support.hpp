#pragma once
// Helpers shared by the VTK workstation tests: a session with offscreen workstations, pixel
// lookups in NPC terms, and pixel counting.
#include <phigs/matrix.hpp>
#include <phigs/vtk/workstation.hpp>

#include "../geometry/odd_even_oracle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace phigs::vtk::testing {

using phigs::testing::insideOddEven;
using phigs::testing::pentagram;

using Rgb = std::array<std::uint8_t, 3>;
inline constexpr Rgb black{0, 0, 0}, white{255, 255, 255}, red{255, 0, 0}, green{0, 255, 0}, blue{0, 0, 255},
    yellow{255, 255, 0}, orange{255, 140, 0};

inline constexpr WorkstationId W1{1}, W2{2};

/// A PHIGS session with the VTK types registered and errors collected.
struct Session {
  Phigs phigs;
  std::vector<std::pair<ErrorCode, std::string>> errors;

  explicit Session(Options options = {}) {
    phigs.setErrorHandler([this](ErrorCode code, std::string_view fn) { errors.emplace_back(code, std::string(fn)); });
    registerWorkstationTypes(phigs, options);
  }
  /// Opens an offscreen workstation (no PNG) with colours 2 red, 3 green, 4 blue, 5 yellow.
  VtkWorkstation& open(WorkstationId id = W1, const std::string& connection = {}) {
    EXPECT_EQ(phigs.openWorkstation(id, offscreenType, connection), ErrorCode::None);
    phigs.setColourRepresentation(id, 2, {1, 0, 0});
    phigs.setColourRepresentation(id, 3, {0, 1, 0});
    phigs.setColourRepresentation(id, 4, {0, 0, 1});
    phigs.setColourRepresentation(id, 5, {1, 1, 0});
    return ws(id);
  }
  VtkWorkstation& ws(WorkstationId id = W1) { return dynamic_cast<VtkWorkstation&>(*phigs.workstation(id)); }
  /// Builds structure `id` with the calls in `body`.
  void structure(int id, const std::function<void(Phigs&)>& body) {
    phigs.openStructure(StructureId{id});
    body(phigs);
    phigs.closeStructure();
  }
  /// Builds structure `id` to be drawn by depth (HLHSR mode ZBUFF, identifier ON): `id` sets
  /// the identifier and executes structure `id + 1000`, which `body` builds, so the element
  /// numbers of body's primitives are the same as in a structure of their own.
  void depthSorted(int id, const std::function<void(Phigs&)>& body, WorkstationId ws = W1) {
    phigs.setHlhsrMode(ws, hlhsrModeZbuffer);
    phigs.updateWorkstation(ws);
    structure(id + 1000, body);
    structure(id, [id](Phigs& ph) {
      ph.setHlhsrIdentifier(hlhsrIdentifierOn);
      ph.executeStructure(StructureId{id + 1000});
    });
  }
  Image show(WorkstationId id = W1) {
    phigs.updateWorkstation(id);
    return ws(id).capture();
  }
};

/// The pixel containing NPC point (x, y) under the default workstation transformation.
inline Rgb at(const Image& image, double x, double y) {
  return image.at(static_cast<int>(x * image.width), static_cast<int>(y * image.height));
}

inline int count(const Image& image, const Rgb& colour, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) {
  if (x1 < 0) x1 = image.width - 1;
  if (y1 < 0) y1 = image.height - 1;
  int n = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) n += image.at(x, y) == colour;
  return n;
}

/// Distinct colours in an image (an aliased picture has a handful, an antialiased one many).
inline std::size_t distinctColours(const Image& image) {
  std::vector<std::uint32_t> seen;
  for (std::size_t i = 0; i < image.rgb.size(); i += 3)
    seen.push_back(std::uint32_t(image.rgb[i]) << 16 | std::uint32_t(image.rgb[i + 1]) << 8 | image.rgb[i + 2]);
  std::sort(seen.begin(), seen.end());
  return static_cast<std::size_t>(std::unique(seen.begin(), seen.end()) - seen.begin());
}

/// Runs of `colour` along a row (`column` false: row y) or a column (column x): lengths of the
/// maximal lit stretches.
inline std::vector<int> runsAlong(const Image& image, int line, bool column, const Rgb& colour) {
  std::vector<int> out;
  int length = 0;
  for (int i = 0; i < (column ? image.height : image.width); ++i) {
    if ((column ? image.at(line, i) : image.at(i, line)) == colour) {
      ++length;
    } else if (length > 0) {
      out.push_back(length);
      length = 0;
    }
  }
  if (length > 0) out.push_back(length);
  return out;
}

/// Runs of `colour` along row y.
inline std::vector<int> runs(const Image& image, int y, const Rgb& colour) {
  return runsAlong(image, y, false, colour);
}
/// Runs of `colour` along column x.
inline std::vector<int> columnRuns(const Image& image, int x, const Rgb& colour) {
  return runsAlong(image, x, true, colour);
}

/// The bounding box of the pixels of `colour` (x0 > x1 when there are none).
struct InkBox {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, pixels = 0;
  bool empty() const { return pixels == 0; }
  double centreX() const { return (x0 + x1 + 1) / 2.0; }
  double centreY() const { return (y0 + y1 + 1) / 2.0; }
};
inline InkBox inkBox(const Image& image, const Rgb& colour) {
  InkBox box;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y) == colour) {
        box.x0 = std::min(box.x0, x), box.x1 = std::max(box.x1, x);
        box.y0 = std::min(box.y0, y), box.y1 = std::max(box.y1, y);
        ++box.pixels;
      }
  return box;
}

/// Pixels that differ between two images of the same size.
inline int differingPixels(const Image& a, const Image& b) {
  int n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) n += a.at(x, y) != b.at(x, y);
  return n;
}

inline std::vector<Point2> square(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// Structure 1: HOLLOW squares (red boundary) with dashed yellow edges on top, 1 and 3 px wide;
/// the lower one's bottom side is row 100, the upper one's row 400, from x = 100 to 500.
inline void hollowAreasWithDashedEdges(Session& s) {
  s.structure(1, [](Phigs& ph) {
    ph.setInteriorStyle(InteriorStyle::Hollow);
    ph.setInteriorColourIndex(2);
    ph.setEdgeFlag(EdgeFlag::On);
    ph.setEdgeColourIndex(5);
    ph.setEdgetype(2);
    const auto pixel = [](int i) { return (i + 0.5) / 600.0; };
    ph.fillArea(square(pixel(100), pixel(100), pixel(500), pixel(250)));
    ph.setEdgewidthScaleFactor(3);
    ph.fillArea(square(pixel(100), pixel(400), pixel(500), pixel(550)));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
}

/// A perspective view looking down −z (VRC = WC), the projection reference point at
/// (0, 0, 2), the window [−1, 1]² on the view plane z = 0 filling NPC, back plane z = −2 and
/// front plane z = 1.9 (NPC z 0 and 1). A point (x, y, z) in front of the PRP lands at NPC
/// (0.5 + x / (2 − z), 0.5 + y / (2 − z)); a point behind it (z > 2) is not visible.
inline ViewRepresentation3 perspectiveView() {
  ViewMapping3 mapping;
  mapping.umin = mapping.vmin = -1;
  mapping.umax = mapping.vmax = 1;
  mapping.projection = ProjectionType::Perspective;
  mapping.projectionReferencePoint = {0, 0, 2};
  mapping.viewPlaneDistance = 0;
  mapping.backPlaneDistance = -2;
  mapping.frontPlaneDistance = 1.9;
  const auto m = evaluateViewMappingMatrix3(mapping);
  EXPECT_EQ(m.error, ErrorCode::None);
  ViewRepresentation3 view;
  view.mapping = m.value;
  return view;
}

/// Pixels whose colour disagrees with the odd-even rule at their centre (NPC = pixel / size):
/// `colour` inside, anything else outside.
inline int parityMismatches(const Image& image, const std::vector<std::vector<Point2>>& contours, const Rgb& colour) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Point2 centre((x + 0.5) / image.width, (y + 0.5) / image.height);
      n += (image.at(x, y) == colour) != insideOddEven(contours, centre);
    }
  return n;
}

/// A solid red square over the middle of workstation 1 (structure 1: name 1, pick id 4, the
/// fill area is element 5), posted, and pickable through the pick filter.
inline void pickableSquare(Session& s) {
  s.phigs.setColourRepresentation(W1, 2, {1, 0, 0});
  s.structure(1, [](Phigs& ph) {
    ph.addNamesToSet({1});
    ph.setPickIdentifier(4);
    ph.setInteriorStyle(InteriorStyle::Solid);
    ph.setInteriorColourIndex(2);
    ph.fillArea(square(0.4, 0.4, 0.6, 0.6));
  });
  s.phigs.postStructure(W1, StructureId{1}, 0.5);
  s.phigs.setPickFilter(W1, Filter{NameSet::of({1}), {}});
}

/// The output of a shell command (xdotool), or "" if it failed.
inline std::string shell(const std::string& command) {
  std::string out;
  if (FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r")) {
    char buffer[256];
    while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
    if (pclose(pipe) != 0) return "";
  }
  return out;
}

}  // namespace phigs::vtk::testing
