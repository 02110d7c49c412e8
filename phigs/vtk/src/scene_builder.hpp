#pragma once
// Private to phigs::vtk: turns the traversal of one posted network into CPU-side batches of
// pre-transformed geometry (device pixels), split into fixed-size chunks so that an edit
// re-uploads only the chunks whose data changed.
#include "font.hpp"

#include <phigs/traverser.hpp>
#include <phigs/vtk/workstation.hpp>
#include <phigs/workstation.hpp>

#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <compare>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

namespace phigs::vtk::detail {

/// The line and edge widths and marker sizes this workstation draws, in device pixels: a scale
/// factor s draws clamp(s · nominal, min, max) (its description reports them in DC).
inline constexpr double nominalLinewidth = 1.0, minLinewidth = 1.0, maxLinewidth = 16.0;
inline constexpr double nominalMarkerSize = 9.0, minMarkerSize = 1.0, maxMarkerSize = 128.0;
/// The width in pixels of a line (edge) drawn with scale factor `s`, and the size of a marker
/// (a NaN draws the smallest).
inline double linePixels(double s) {
  const double w = s * nominalLinewidth;
  return w >= minLinewidth ? std::min(w, maxLinewidth) : minLinewidth;
}
inline double markerPixels(double s) {
  const double w = s * nominalMarkerSize;
  return w >= minMarkerSize ? std::min(w, maxMarkerSize) : minMarkerSize;
}

/// Distance in device pixels between neighbouring lines of a hatch style (divided by the zoom,
/// like marker sizes, so it stays this many pixels on the screen).
inline constexpr double hatchSpacing = 8.0;
/// At most this many lines of one hatch family are cut per area: past a zoom of about 250 the
/// spacing on the screen widens instead (the lines are cut over the whole clip box, which the
/// zoomed camera shows only part of).
inline constexpr double maxHatchLines = 20000;
/// Interior style PATTERN draws at most this many pattern cells per area (counted over the
/// cells the bounding boxes of its triangles cover); an area that would need more is filled
/// solid in the pattern's average colour.
inline constexpr double maxPatternCells = 65536;
/// The line directions (radians from the device x axis) of hatch style `index`: 1 horizontal,
/// 2 vertical, 3 +45°, 4 −45°, 5 horizontal and vertical, 6 both diagonals; any other index is
/// drawn as style 1 (ISO: an unavailable interior style index uses 1).
std::vector<double> hatchAngles(int index);

class VectorRecorder;

/// Lines (polylines, edges, markers, hollow boundaries) or triangles (fills, text, dots).
enum class BatchKind : std::uint8_t { Lines = 0, Triangles = 1 };

/// What shares one VTK actor: the kind, the line width (GL state) and the view (clip box).
struct BatchKey {
  BatchKind kind = BatchKind::Lines;
  float width = 1.0f;
  int view = 0;
  auto operator<=>(const BatchKey&) const = default;
};

/// VTK's vtkIdType (64-bit ids; checked where VTK is included), so that VTK's cell arrays can
/// share the chunk's offsets and connectivity as they are.
using CellIndex = long long;

/// One polydata's worth of geometry: points in device pixels, cells as offsets/connectivity,
/// and per cell its RGB colour and primitive record. The polydata drawing a chunk shares these
/// arrays (no copy), so a chunk is not changed once built, and lives as long as its actor.
struct Chunk {
  std::vector<float> points;  // x, y, z
  std::vector<CellIndex> offsets{0};
  std::vector<CellIndex> connectivity;
  std::vector<std::uint8_t> colours;  // r, g, b per cell
  std::vector<std::int32_t> records;  // per cell
  int distinctRecords = 0;
  std::array<float, 6> bounds{};  ///< of the points: x min, x max, y min, y max, z min, z max
  /// Device pixels as built → device pixels now: the identity, or the actor matrix of a chunk
  /// that moved with a transformation (moveScene) instead of being drawn again.
  Matrix4 placement{1.0};
  bool operator==(const Chunk&) const = default;
  std::size_t cells() const noexcept { return records.size(); }
};

/// A drawn primitive instance: where its pick path lives and which name set it carried.
struct PrimitiveRecord {
  std::uint32_t pathBegin = 0;
  std::uint32_t pathSize = 0;
  std::uint32_t nameSet = 0;
  StructureId structure{};
  int element = 0;
  int pickIdentifier = 0;
};

/// RootScene::fixed of a primitive drawn at a depth of its own (HLHSR mode NONE, identifier OFF).
inline constexpr std::uint8_t ownDepth = 2;

/// Everything one posted network draws.
struct RootScene {
  std::map<BatchKey, std::vector<Chunk>> batches;
  std::vector<PrimitiveRecord> records;
  std::vector<PickPathItem> paths;
  std::vector<NameSet> nameSets;
  std::vector<StructureId> visited;  ///< sorted: the structures of the network
  bool screenSized = false;          ///< has markers, dashes or hatches (depend on the camera zoom)
  /// Per record: 1 if a matrix cannot move what it drew (sized or placed in device pixels:
  /// markers, dashes, hatches, text; or cut by the clipping before the divide, or not finite);
  /// ownDepth if it lies at a depth the HLHSR mode gave it, which only a matrix keeping device
  /// z moves it to.
  std::vector<std::uint8_t> fixed;
  /// Per record, only with DeviceSetup::recordMatrices: its MC → device matrix (view · C) as
  /// drawn now; what moveScene compares the new traversal with.
  std::vector<Matrix4> matrices;
};

/// An axis-aligned clip box in device pixels.
struct ClipBox {
  double min[3], max[3];
};

/// What the builder needs to know about the device.
struct DeviceSetup {
  const Workstation* workstation = nullptr;
  int width = 600, height = 600;
  /// 1 / camera zoom: screen-sized things (markers, dash lengths) are divided by the zoom.
  double screenScale = 1.0;
  /// Primitive instances per chunk (an edit re-uploads the chunks whose data changed). A network
  /// of more than maxChunks · chunkRecords instances gets chunks twice, four times, ... as large:
  /// every actor costs a fixed time per frame (measured in docs/vtk.md: 122 actors of 8192 made a
  /// 10^6-instance frame 1.5x slower than one merged polydata), and powers of two keep the chunk
  /// boundaries, so the kept chunks, stable while the network's size changes a little.
  std::size_t chunkRecords = 8192;
  std::size_t maxChunks = 16;
  Colour highlight{1.0, 0.55, 0.0};
  /// The pick echo: the primitive at the end of this path is drawn highlighted (may be null).
  const PickPath* echo = nullptr;
  /// Vector output (vector_recorder.hpp): receives every stroke, polygon, fill area (as its
  /// clipped contours) and glyph the builder emits, in device space. Null for VTK drawing.
  VectorRecorder* recorder = nullptr;
  /// Keep each record's matrix (RootScene::matrices), so that the scene can be moved later.
  bool recordMatrices = false;
};

/// A chunk moveScene gave a new placement.
struct MovedChunk {
  BatchKey key;
  std::size_t index = 0;
};

/// Moves a built scene (built with recordMatrices) after edits that only replaced
/// transformation elements: the network is traversed again for its matrices only, and a chunk
/// whose records all moved by one device matrix D gets placement D · placement, keeping its
/// points. D must be affine and keep the device z direction (translations, turns about the
/// viewing direction, scalings: the painter's-order lift along z stays along z), and what
/// moves must not be fixed. Returns false, with the scene unchanged, when it cannot be moved
/// that way (it must then be built again); else the chunks that moved.
bool moveScene(RootScene& scene, const StructureStore& store, StructureId root, const DeviceSetup& setup,
               std::vector<MovedChunk>& moved);
/// WC → device pixels for a view: its mapping and orientation matrices to NPC, then the
/// workstation transformation `device`.
Matrix4 viewDeviceMatrix(const Workstation& ws, int view, const Matrix4& device);

/// The records per chunk for a network of `primitives` instances (see DeviceSetup::chunkRecords).
std::size_t chunkRecordsFor(const DeviceSetup& setup, double primitives);

/// NPC → device pixels: the workstation transformation (uniform x/y scale, window to the lower
/// left of the viewport; z scaled by the same factor so that rotating keeps shapes).
Matrix4 deviceTransform(const Workstation& ws, int width, int height);
/// The clip box of a view in device pixels: its clip limits (where its indicators clip)
/// intersected with the workstation window.
ClipBox clipBox(const Workstation& ws, int view, int width, int height);

/// Tessellations and glyphs shared by all traversals of a workstation.
class GeometryCache {
 public:
  struct Triangulation {
    std::vector<Point3> points;           // the element's points, flattened (validates the entry)
    std::vector<Point3> vertices;         // points, then the crossings the tessellator added (MC)
    std::vector<std::int32_t> triangles;  // indices into vertices
  };
  /// The triangles that fill a planar area by the odd-even rule (concave, self-intersecting,
  /// holed, crossing contours); cached per element.
  const Triangulation& triangulate(const void* element, const std::vector<std::vector<Point3>>& sets);
  /// The filled glyph of a character in PHIGS text font `font`, one cap height high.
  const FontGlyph& glyph(int font, char32_t codePoint) { return fonts_.glyph(font, codePoint); }
  /// The text fonts (faces and glyphs are loaded once per workstation).
  FontLibrary& fonts() { return fonts_; }
  /// Forgets tessellations (their elements may have been edited or freed).
  void clearTessellations() { triangulations_.clear(); }

 private:
  std::unordered_map<const void*, Triangulation> triangulations_;
  FontLibrary fonts_;
};

/// The traversal observer that fills a RootScene.
class SceneBuilder : public TraversalObserver {
 public:
  SceneBuilder(const DeviceSetup& setup, GeometryCache& cache);
  /// Traverses `root` and returns what it draws.
  RootScene build(const StructureStore& store, StructureId root);

  /// EXECUTEs plus primitives drawn per posted structure before the traversal is stopped (with
  /// a warning): a few lines of program can build 2^50 instances, which no memory holds.
  static constexpr std::uint64_t maxWork = maxDrawnElementVisits;

  TraversalEvents wantedEvents() const override { return TraversalEvents::Executes | TraversalEvents::Primitives; }
  void execute(const TraversalContext& at, StructureId child, const TraversalState& state) override;
  void primitive(const TraversalContext& at, const Element& e, const TraversalState& state) override;

 private:
  struct Projected {
    float x, y, z;
  };
  /// A view's MC-independent part: NPC·view matrices then the workstation transformation, and
  /// the device z of the front of its clip box (front clipping plane or workstation window).
  struct ViewDevice {
    Matrix4 matrix;
    ClipBox box;              ///< the view's clip box in device pixels
    double front = 0;         ///< box.max[2]: the front of the clip box
    Matrix4 inverse{1.0};     ///< matrix⁻¹: takes WC half-spaces to device space
    bool invertible = false;  ///< false for a projection viewport without depth
  };
  using Homogeneous = glm::dvec4;
  const ViewDevice& viewDevice(int view);
  bool project(const Matrix4& m, const Point3& p, Projected& out) const;  // adds the lift
  /// m·p for each point into `out`; false if one of them is not finite.
  static bool transform(const Matrix4& m, const std::vector<Point3>& points, std::vector<Homogeneous>& out);
  /// Kept by the clipping before the perspective divide: in front of the projection reference
  /// point, behind the front of the clip box and inside the modelling clipping half-spaces.
  bool kept(const Homogeneous& r) const noexcept;
  /// The clipping planes of the current primitive: the two view planes, then its modelling
  /// clipping half-spaces (modelPlanes_).
  std::size_t planeCount() const noexcept { return 2 + modelPlanes_.size(); }
  /// Signed distance of r from clipping plane `plane` (kept where ≥ 0).
  double distance(std::size_t plane, const Homogeneous& r) const noexcept;
  /// The parameter interval [t0, t1] of the segment a→b kept by every plane; false if none.
  bool clipSegment(const Homogeneous& a, const Homogeneous& b, double& t0, double& t1) const noexcept;
  /// Sets modelPlanes_ for a primitive drawn with state s in view v.
  void setModelPlanes(const TraversalState& s, const ViewDevice& v);
  Projected divide(const Homogeneous& r) const noexcept;  // adds the lift
  /// The HLHSR mode and identifier decide the current primitive's depth: its own (ZBUFF, ON),
  /// or one for it alone (flat_), with the lift of its place in the traversal.
  void setHlhsr(const TraversalState& s, const ViewDevice& v);
  double depthOf(double z) const noexcept { return (flat_ ? flatDepth_ : z) + currentLift_; }
  static double currentLiftFor(std::size_t records) noexcept;
  /// A closed contour before the divide, cut at the two clipping planes (in place; `scratch` is
  /// working space). Empty, or fewer than 3 points, when nothing of it is kept.
  void clipContour(std::vector<Homogeneous>& polygon, std::vector<Homogeneous>& scratch) const;
  /// A polyline given before the divide, cut at the clipping planes into its visible runs.
  void addClippedPolyline(const BatchKey& key, std::int32_t record, const Homogeneous* pts, std::size_t n, int linetype,
                          bool closed, const Colour& colour, float lift);
  /// Triangles given before the divide, each clipped at the clipping planes.
  void addClippedTriangles(const BatchKey& key, std::int32_t record, const std::vector<Homogeneous>& pts,
                           const std::vector<std::int32_t>& triangles, const Colour& colour);
  std::int32_t addRecord(const TraversalContext& at, const TraversalState& state);
  /// The current record cannot be moved by a matrix (RootScene::fixed).
  void markFixed() noexcept { scene_.fixed.back() = 1; }
  Chunk& chunkFor(const BatchKey& key, std::int32_t record);
  void addPolyline(const BatchKey& key, std::int32_t record, const std::vector<Projected>& pts, int linetype,
                   bool closed, const Colour& colour, float lift);
  void addCell(const BatchKey& key, Chunk& c, const Projected* pts, std::size_t n, bool closed, const Colour& colour,
               std::int32_t record);
  void addTriangles(const BatchKey& key, std::int32_t record, const std::vector<Projected>& pts,
                    const std::vector<std::int32_t>& triangles, const Colour& colour);
  void addMarkers(std::int32_t record, const Matrix4& m, const std::vector<Point3>& points, const TraversalState& s,
                  const Colour& colour);
  void addFill(std::int32_t record, const Element& e, const Matrix4& m, const std::vector<std::vector<Point3>>& sets,
               const TraversalState& s, bool highlight);
  /// Interior style HATCH: the hatch lines of style `s.interiorStyleIndex`, cut in device
  /// pixels by the odd-even rule from the area's contours in homogeneous_.
  void addHatch(std::int32_t record, const std::vector<std::vector<Point3>>& sets, const TraversalState& s,
                const Colour& colour);
  /// Interior style PATTERN: the area's triangles cut into the cells of the pattern box.
  void addPattern(std::int32_t record, const Element& e, const Matrix4& m, const std::vector<std::vector<Point3>>& sets,
                  const TraversalState& s, bool highlight);
  /// CELL ARRAY (3): each cell two triangles in its colour index's colour, as the colour table
  /// has it when the scene is built (nearest cell, no interpolation).
  void addCells(std::int32_t record, const Matrix4& m, const CellParallelogram& paral, const ColourIndexArray& colours,
                const TraversalState& s, bool highlight);
  void addText(std::int32_t record, const Matrix4& m, const Point3& position, const Vector3& d1, const Vector3& d2,
               const std::string& text, const TraversalState& s, const Colour& colour);
  void addAnnotation(std::int32_t record, const Point3& referencePoint, const Vector3& offset, const std::string& text,
                     const TraversalState& s, const Colour& colour);

  // Vector output (only with setup_.recorder): a fill area as its contours clipped at the two
  // clipping planes (Sutherland-Hodgman per contour keeps the odd-even region), and a glyph as
  // text; while they are recorded, the triangles drawing the same thing are not.
  void recordArea(std::int32_t record, int view, const Homogeneous* pts, const std::vector<std::size_t>& sizes,
                  const Colour& colour);
  void recordGlyph(std::int32_t record, int view, const Colour& colour, int font, char32_t codePoint, const Matrix4& m,
                   const Point3& origin, const Vector3& base, const Vector3& up, const Vector2& centre);

  DeviceSetup setup_;
  bool recordTriangles_ = true;
  GeometryCache& cache_;
  std::uint64_t work_ = 0;
  std::size_t chunkRecords_ = 8192;  // for this network (chunkRecordsFor)
  Matrix4 device_{1.0};
  std::map<int, ViewDevice> viewDevice_;
  double front_ = 0;  // the front clip of the current primitive's view (device z)
  // The current primitive's modelling clipping half-spaces as linear forms on device-space
  // homogeneous points (ρ·r ≥ 0 inside): the WC plane π = (n, −n·p) times the view's inverse,
  // so ρ·(V·X) = π·X. Clipped on the CPU with the view planes: any number of them.
  std::vector<glm::dvec4> modelPlanes_;
  std::vector<Homogeneous> trianglePolygon_, triangleNext_;
  // Scratch buffers reused from primitive to primitive.
  std::vector<Homogeneous> homogeneous_, clipped_;
  std::vector<Projected> projected_, run_;
  RootScene scene_;
  std::vector<StructureId> visited_;
  std::size_t lastNameSet_ = 0;
  double currentLift_ = 0;  // painter's-order depth lift of the current primitive
  bool flat_ = false;       // the current primitive is drawn at flatDepth_, not its own depth
  double flatDepth_ = 0;
  std::size_t overlays_ = 0;  // primitives with HLHSR identifier OFF in mode ZBUFF so far
};

}  // namespace phigs::vtk::detail
