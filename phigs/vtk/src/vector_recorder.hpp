#pragma once
// Private to phigs::vtk: what the scene builder draws, kept as device-space vector items for
// the SVG, PDF and EPS writers (vector_output.cpp). The builder calls it only when
// DeviceSetup::recorder is set, so normal VTK drawing costs nothing extra.
#include <phigs/vtk/vector_output.hpp>
#include <phigs/workstation.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace phigs::vtk::detail {

/// A point in device pixels (origin lower left, y up) with its painter's-order depth (larger z
/// is nearer the viewer, the builder's lifts included).
struct DevicePoint {
  double x = 0, y = 0, z = 0;
};

/// A character of a text run: where its glyph's origin (left of its body, on the baseline)
/// lands and the device-space images of the glyph's unit vectors (one cap height along the
/// text's base and up vectors, expansion included): the glyph's local affine transformation.
struct VectorGlyph {
  char32_t codePoint = 0;
  DevicePoint origin;
  double base[2] = {1, 0};  ///< d(device)/d(glyph x)
  double up[2] = {0, 1};    ///< d(device)/d(glyph y)
};

/// One element of the vector picture.
struct VectorItem {
  enum class Kind : std::uint8_t {
    Stroke,     ///< open or closed polylines, `width` pixels wide
    Area,       ///< a fill area: its clipped contours, filled by the even-odd rule as one path
    Triangles,  ///< filled polygons (triangles, cells) whose union is filled (non-zero)
    Text,       ///< glyphs of one text primitive in PHIGS font `font`
  };
  Kind kind = Kind::Stroke;
  std::int32_t record = 0;  ///< the primitive (its index in the network's records)
  int view = 0;             ///< the view whose clip box clips it
  Colour colour;
  double width = 1.0;
  std::vector<std::vector<DevicePoint>> paths;  ///< subpaths (Stroke, Area, Triangles)
  std::vector<bool> closed;                     ///< per subpath
  int font = 1;
  std::vector<VectorGlyph> glyphs;  ///< Text
  std::size_t sequence = 0;         ///< emission order within its network
  /// The painter's-order depth: the mean z of its points (glyph origins for text).
  double depth() const;
};

/// Collects what the builder draws, network by network (call beginNetwork before each).
/// Consecutive pieces of one primitive with the same kind, view, colour and width become one
/// item: the dashes of a dashed polyline are one path, an area with edges two.
class VectorRecorder {
 public:
  /// Starts the next posted network (in ascending priority, as the layers are drawn).
  void beginNetwork() { networks_.emplace_back(); }
  /// A polyline (a dash, a marker stroke, a run between clipping cuts).
  template <class P>
  void stroke(std::int32_t record, int view, double width, const Colour& colour, const P* pts, std::size_t n,
              bool closed) {
    add(VectorItem::Kind::Stroke, record, view, width, colour, pts, n, closed);
  }
  /// A filled convex polygon (a triangle, a cell of a triangle batch).
  template <class P>
  void polygon(std::int32_t record, int view, const Colour& colour, const P* pts, std::size_t n) {
    add(VectorItem::Kind::Triangles, record, view, 1.0, colour, pts, n, true);
  }
  /// Starts a fill area (its contours follow through areaContour).
  void beginArea(std::int32_t record, int view, const Colour& colour);
  /// A clipped contour of the area begun last.
  void areaContour(std::vector<DevicePoint> contour);
  /// A glyph of a text primitive.
  void glyph(std::int32_t record, int view, const Colour& colour, int font, const VectorGlyph& g);

  /// The items in drawing order: networks in the order begun, and within each the items sorted
  /// by depth, farther first, ties (stable) in the order they were drawn.
  std::vector<const VectorItem*> ordered() const;

 private:
  template <class P>
  void add(VectorItem::Kind kind, std::int32_t record, int view, double width, const Colour& colour, const P* pts,
           std::size_t n, bool closed) {
    std::vector<DevicePoint> path(n);
    for (std::size_t i = 0; i < n; ++i) path[i] = {pts[i].x, pts[i].y, pts[i].z};
    item(kind, record, view, width, colour).paths.push_back(std::move(path));
    networks_.back().back().closed.push_back(closed);
  }
  /// The current item if it matches, else a new one.
  VectorItem& item(VectorItem::Kind kind, std::int32_t record, int view, double width, const Colour& colour);

  std::vector<std::vector<VectorItem>> networks_;
};

/// Writes the recorded picture of `ws` (a `width` x `height` pixel display surface: background,
/// then the items in order, each clipped at its view's clip box) to `path`. Returns an error
/// message, empty on success.
std::string writeVectorFile(const VectorRecorder& recorder, const Workstation& ws, int width, int height,
                            VectorFormat format, const std::string& path, VectorStats* stats);

}  // namespace phigs::vtk::detail
