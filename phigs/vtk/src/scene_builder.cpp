#include "scene_builder.hpp"
#include "vector_recorder.hpp"

#include <phigs/gdp.hpp>
#include <phigs/traversal_size.hpp>
#include <phigs/workstation_description.hpp>

#include <phigs/geometry/hatch.hpp>
#include <phigs/geometry/plane.hpp>
#include <phigs/geometry/tessellation.hpp>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <type_traits>

namespace phigs::vtk::detail {

namespace {

/// The half size in device pixels of marker type 1, the smallest dot.
constexpr double dotHalfSize = 1.5;
/// Lines are lifted this far towards the viewer so that edges and markers drawn on a fill
/// area at the same depth stay visible (the fill is not "later" in a z-buffer).
constexpr float lineLift = 0.05f;
/// The HOLLOW boundary lies this far towards the viewer, below the edge drawn on it (at
/// lineLift): where both are drawn the edge wins the depth test by about 400 steps of a
/// 24-bit buffer, whatever the rasteriser does with equal depths (the EGL and GLX paths broke
/// such ties differently).
constexpr float boundaryLift = lineLift / 2;
/// Painter's order among coplanar primitives of one network (PHIGS without HLHSR draws later
/// over earlier): each primitive is lifted this far towards the viewer per traversal step.
/// Coplanar areas then differ by a few depth-buffer steps (a 24-bit buffer over about a
/// thousand pixels of depth resolves 6e-5 px); 100 000 primitives lift the last by 40 px.
constexpr double orderLift = 4e-4;
/// HLHSR identifier OFF in mode ZBUFF: such primitives lie overlayDepth px behind the front of
/// their clip box (in front of what the depth buffer sorts, except within that distance of the
/// front), each overlayLift nearer than the one before, up to overlayDepth: the order of the
/// first 1000 of a network is kept.
constexpr double overlayDepth = 0.5;
constexpr double overlayLift = 4e-4;

/// On/off lengths in pixels of PHIGS linetypes 2 (dashed), 3 (dotted), 4 (dash-dotted).
std::span<const double> dashPattern(int linetype) {
  static constexpr std::array<double, 2> dashed{12.0, 6.0};
  static constexpr std::array<double, 2> dotted{2.0, 4.0};
  static constexpr std::array<double, 4> dashDot{12.0, 4.0, 2.0, 4.0};
  switch (linetype) {
    case 2:
      return dashed;
    case 3:
      return dotted;
    case 4:
      return dashDot;
    default:
      return {};
  }
}

/// Primitives are clipped before the perspective divide at w = nearW, just in front of the
/// projection reference point (the PHIGS mapping has w = 1 on the back plane, so this is a
/// millionth of the PRP's distance to it), and at the front of the view's clip box.
constexpr double nearW = 1e-6;

bool finite(const glm::dvec4& r) {
  return std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.z) && std::isfinite(r.w);
}

/// Signed distances of a homogeneous point from the two clipping planes (kept where ≥ 0).
std::array<double, 2> clipDistances(const glm::dvec4& r, double front) { return {r.w - nearW, front * r.w - r.z}; }

/// Frees a vector's growth slack (up to half of it) when there is more than an eighth.
template <class T>
void fit(std::vector<T>& v) {
  if (v.capacity() - v.size() > v.size() / 8) v.shrink_to_fit();
}

std::array<float, 6> boundsOf(const std::vector<float>& points) {
  std::array<float, 6> b{};
  if (points.empty()) return b;
  for (int axis = 0; axis < 3; ++axis) b[2 * axis] = b[2 * axis + 1] = points[static_cast<std::size_t>(axis)];
  for (std::size_t i = 0; i < points.size(); i += 3)
    for (std::size_t axis = 0; axis < 3; ++axis) {
      b[2 * axis] = std::min(b[2 * axis], points[i + axis]);
      b[2 * axis + 1] = std::max(b[2 * axis + 1], points[i + axis]);
    }
  return b;
}

void fit(Chunk& c) {
  fit(c.points);
  fit(c.offsets);
  fit(c.connectivity);
  fit(c.colours);
  fit(c.records);
}

/// The number of points of each contour.
std::vector<std::size_t> contourSizes(const std::vector<std::vector<Point3>>& sets) {
  std::vector<std::size_t> sizes;
  for (const auto& set : sets) sizes.push_back(set.size());
  return sizes;
}

std::uint8_t toByte(double c) { return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0)); }

}  // namespace

std::size_t chunkRecordsFor(const DeviceSetup& setup, double primitives) {
  std::size_t records = std::max<std::size_t>(setup.chunkRecords, 1);
  const double most = static_cast<double>(std::max<std::size_t>(setup.maxChunks, 1));
  while (static_cast<double>(records) * most < primitives && records < (std::size_t{1} << 30)) records *= 2;
  return records;
}

Matrix4 deviceTransform(const Workstation& ws, int width, int height) {
  const Limit3& w = ws.window();
  const Limit3& v = ws.viewport();
  const double vx0 = v.xmin * width, vx1 = v.xmax * width;
  const double vy0 = v.ymin * height, vy1 = v.ymax * height;
  // ISO: the same factor in x and y (the smaller ratio), window at the viewport's lower left.
  const double s = std::min((vx1 - vx0) / (w.xmax - w.xmin), (vy1 - vy0) / (w.ymax - w.ymin));
  Matrix4 m(1.0);
  entry(m, 0, 0) = s;
  entry(m, 0, 3) = vx0 - s * w.xmin;
  entry(m, 1, 1) = s;
  entry(m, 1, 3) = vy0 - s * w.ymin;
  entry(m, 2, 2) = s;
  entry(m, 2, 3) = -s * w.zmin;
  return m;
}

ClipBox clipBox(const Workstation& ws, int view, int width, int height) {
  const Limit3& w = ws.window();
  const ViewRepresentation3& v = ws.view(view);
  Limit3 box = w;
  if (v.xyClip) {
    box.xmin = std::max(box.xmin, v.clipLimits.xmin);
    box.xmax = std::min(box.xmax, v.clipLimits.xmax);
    box.ymin = std::max(box.ymin, v.clipLimits.ymin);
    box.ymax = std::min(box.ymax, v.clipLimits.ymax);
  }
  if (v.backClip) box.zmin = std::max(box.zmin, v.clipLimits.zmin);
  if (v.frontClip) box.zmax = std::min(box.zmax, v.clipLimits.zmax);
  const Matrix4 d = deviceTransform(ws, width, height);
  const double s = entry(d, 0, 0);
  const double margin = 1e-3 * s;  // primitives lying exactly on a limit (z = 0) stay
  ClipBox out{};
  const double lo[3] = {box.xmin, box.ymin, box.zmin}, hi[3] = {box.xmax, box.ymax, box.zmax};
  for (int i = 0; i < 3; ++i) {
    out.min[i] = entry(d, i, i) * lo[i] + entry(d, i, 3) - margin;
    out.max[i] = entry(d, i, i) * hi[i] + entry(d, i, 3) + margin;
  }
  return out;
}

// ---- GeometryCache

const GeometryCache::Triangulation& GeometryCache::triangulate(const void* element,
                                                               const std::vector<std::vector<Point3>>& sets) {
  std::vector<Point3> flat;
  for (const auto& s : sets) flat.insert(flat.end(), s.begin(), s.end());
  if (const auto it = triangulations_.find(element); it != triangulations_.end() && it->second.points == flat)
    return it->second;

  Triangulation t;
  t.points = flat;
  t.vertices = std::move(flat);
  // The plane of the area; project along its major axis (an affine map of the plane, so the
  // odd-even region and the crossings' weights carry over).
  const Vector3 n = glm::abs(geometry::areaNormal(sets));
  if (n.x + n.y + n.z > 1e-300) {
    const int axis = n.x >= n.y && n.x >= n.z ? 0 : (n.y >= n.z ? 1 : 2);
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    std::vector<std::vector<Point2>> contours;
    contours.reserve(sets.size());
    for (const auto& s : sets) {
      std::vector<Point2> c;
      c.reserve(s.size());
      for (const Point3& p : s) c.emplace_back(p[u], p[v]);
      contours.push_back(std::move(c));
    }
    geometry::Tessellation tessellation = geometry::tessellate(contours, geometry::WindingRule::OddEven);
    geometry::extendToAddedVertices(tessellation, t.vertices);  // crossings placed on the area
    t.triangles = std::move(tessellation.triangles);
  }
  auto [it, inserted] = triangulations_.insert_or_assign(element, std::move(t));
  return it->second;
}

// ---- SceneBuilder

SceneBuilder::SceneBuilder(const DeviceSetup& setup, GeometryCache& cache)
    : setup_(setup), cache_(cache), device_(deviceTransform(*setup.workstation, setup.width, setup.height)) {}

RootScene SceneBuilder::build(const StructureStore& store, StructureId root) {
  scene_ = RootScene{};
  lastNameSet_ = 0;
  currentLift_ = 0;
  overlays_ = 0;
  visited_.assign(1, root);
  resumeTraversal();
  work_ = 0;
  // Sized before it is built: a few lines can make 2^60 instances, and even the first 2*10^7
  // of them take minutes and gigabytes to draw. The count costs a walk of the network.
  const TraversalSize size = traversalSize(store, root);
  if (size.elementVisits > static_cast<double>(maxWork)) {
    std::cerr << "phigs: warning: structure " << toInt(root) << " is not drawn: its traversal visits "
              << size.elementVisits << " elements (" << size.structureInstances
              << " structure instances), more than the " << maxWork << " a picture can hold\n";
    scene_.visited = store.network(root);
    std::sort(scene_.visited.begin(), scene_.visited.end());
    visited_.clear();
    return std::move(scene_);
  }
  chunkRecords_ = chunkRecordsFor(setup_, size.primitiveVisits);
  Traverser(store).traverse(root, *this);
  for (auto& [key, chunks] : scene_.batches) {
    fit(chunks.back());
    for (Chunk& c : chunks) c.bounds = boundsOf(c.points);
  }
  if (stopped())  // cannot happen after the sizing; kept as the guarantee it is
    std::cerr << "phigs: warning: structure " << toInt(root) << " was drawn only up to " << maxWork
              << " EXECUTEs and primitives (its network has more instances than a picture can hold)\n";
  std::sort(visited_.begin(), visited_.end());
  visited_.erase(std::unique(visited_.begin(), visited_.end()), visited_.end());
  scene_.visited = std::move(visited_);
  visited_.clear();
  return std::move(scene_);
}

void SceneBuilder::execute(const TraversalContext&, StructureId child, const TraversalState&) {
  if (++work_ > maxWork) return stopTraversal();
  visited_.push_back(child);
}

Matrix4 viewDeviceMatrix(const Workstation& ws, int view, const Matrix4& device) {
  // p_NPC = Map · Ori · C · p, then the workstation transformation to device pixels.
  const ViewRepresentation3& v = ws.view(view);
  return device * v.mapping * v.orientation;
}

const SceneBuilder::ViewDevice& SceneBuilder::viewDevice(int view) {
  auto it = viewDevice_.find(view);
  if (it == viewDevice_.end()) {
    const ClipBox box = clipBox(*setup_.workstation, view, setup_.width, setup_.height);
    ViewDevice v{viewDeviceMatrix(*setup_.workstation, view, device_), box, box.max[2]};
    const double det = glm::determinant(v.matrix);
    v.invertible = std::isfinite(det) && det != 0.0;
    if (v.invertible) v.inverse = glm::inverse(v.matrix);
    it = viewDevice_.emplace(view, v).first;
  }
  return it->second;
}

bool SceneBuilder::project(const Matrix4& m, const Point3& p, Projected& out) const {
  const Homogeneous r = m * Homogeneous(p, 1.0);
  if (!(r.w >= nearW) || !finite(r)) return false;  // behind the projection reference point
  out = divide(r);
  return true;
}

bool SceneBuilder::transform(const Matrix4& m, const std::vector<Point3>& points, std::vector<Homogeneous>& out) {
  out.resize(points.size());
  bool ok = true;
  for (std::size_t i = 0; i < points.size(); ++i) {
    out[i] = m * Homogeneous(points[i], 1.0);
    ok = ok && finite(out[i]);
  }
  return ok;
}

bool SceneBuilder::kept(const Homogeneous& r) const noexcept {
  if (!(r.w >= nearW && r.z <= front_ * r.w)) return false;
  for (const glm::dvec4& plane : modelPlanes_)
    if (glm::dot(plane, r) < 0) return false;
  return true;
}

double SceneBuilder::distance(std::size_t plane, const Homogeneous& r) const noexcept {
  return plane < 2 ? clipDistances(r, front_)[plane] : glm::dot(modelPlanes_[plane - 2], r);
}

bool SceneBuilder::clipSegment(const Homogeneous& a, const Homogeneous& b, double& t0, double& t1) const noexcept {
  t0 = 0;
  t1 = 1;
  for (std::size_t k = 0; k < planeCount(); ++k) {
    const double da = distance(k, a), db = distance(k, b);
    if (da < 0 && db < 0) return false;
    if (da < 0)
      t0 = std::max(t0, da / (da - db));
    else if (db < 0)
      t1 = std::min(t1, da / (da - db));
  }
  return t0 <= t1;
}

void SceneBuilder::setModelPlanes(const TraversalState& s, const ViewDevice& v) {
  modelPlanes_.clear();
  if (s.modellingClippingIndicator != ClippingIndicator::Clip || !v.invertible) return;
  for (const HalfSpace3& h : s.modellingClippingVolume()) {
    const glm::dvec4 plane(h.normal, -glm::dot(h.normal, h.point));
    modelPlanes_.push_back(plane * v.inverse);  // the row vector πᵀ·V⁻¹
  }
}

void SceneBuilder::clipContour(std::vector<Homogeneous>& polygon, std::vector<Homogeneous>& scratch) const {
  // Sutherland-Hodgman against each clipping plane: for every point on the kept side the
  // clipped contour winds as the whole one did, so the even-odd region of all the clipped
  // contours of an area is the clipped area.
  for (std::size_t plane = 0; plane < planeCount() && !polygon.empty(); ++plane) {
    scratch.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Homogeneous& a = polygon[i];
      const Homogeneous& b = polygon[(i + 1) % polygon.size()];
      const double da = distance(plane, a), db = distance(plane, b);
      if (da >= 0) scratch.push_back(a);
      if ((da >= 0) != (db >= 0)) scratch.push_back(a + (da / (da - db)) * (b - a));
    }
    polygon.swap(scratch);
  }
}

double SceneBuilder::currentLiftFor(std::size_t records) noexcept { return orderLift * static_cast<double>(records); }

void SceneBuilder::setHlhsr(const TraversalState& s, const ViewDevice& v) {
  const bool zbuffer = setup_.workstation->hlhsrMode() == hlhsrModeZbuffer;
  flat_ = !(zbuffer && s.hlhsrIdentifier == hlhsrIdentifierOn);
  if (!flat_) return;
  // Its own depth replaces the primitive's, so the back of the clip box is clipped here (the
  // actors' clipping planes would see only that depth).
  modelPlanes_.emplace_back(0.0, 0.0, 1.0, -v.box.min[2]);
  if (zbuffer) {
    // Identifier OFF: in front of every primitive the depth buffer sorts, just behind the
    // front of the clip box, in traversal order among themselves (overlayLift per primitive).
    const double lift = std::min(overlayLift * static_cast<double>(overlays_++), overlayDepth - 2 * lineLift);
    flatDepth_ = v.front - overlayDepth + lift - currentLiftFor(scene_.records.size() + 1);
  } else {
    // Mode NONE: one depth for every primitive, the middle of its clip box; the traversal-order
    // lift alone decides, so what is traversed later is drawn over what was traversed earlier.
    flatDepth_ = (v.box.min[2] + v.box.max[2]) / 2;
  }
}

SceneBuilder::Projected SceneBuilder::divide(const Homogeneous& r) const noexcept {
  return {static_cast<float>(r.x / r.w), static_cast<float>(r.y / r.w), static_cast<float>(depthOf(r.z / r.w))};
}

std::int32_t SceneBuilder::addRecord(const TraversalContext& at, const TraversalState& state) {
  PrimitiveRecord r;
  r.pathBegin = static_cast<std::uint32_t>(scene_.paths.size());
  r.pathSize = static_cast<std::uint32_t>(at.path.size());
  for (const PathLevel& level : at.path)
    scene_.paths.push_back(PickPathItem{level.structure, level.pickIdentifier, level.element});
  // Name sets change rarely along a traversal: intern them, checking the last one first.
  auto& sets = scene_.nameSets;
  if (lastNameSet_ >= sets.size() || !(sets[lastNameSet_] == state.nameSet)) {
    const auto it = std::find(sets.begin(), sets.end(), state.nameSet);
    lastNameSet_ = static_cast<std::size_t>(it - sets.begin());
    if (it == sets.end()) sets.push_back(state.nameSet);
  }
  r.nameSet = static_cast<std::uint32_t>(lastNameSet_);
  r.structure = at.structure;
  r.element = at.element;
  r.pickIdentifier = state.pickIdentifier;
  scene_.records.push_back(r);
  scene_.fixed.push_back(0);
  currentLift_ = currentLiftFor(scene_.records.size());
  return static_cast<std::int32_t>(scene_.records.size() - 1);
}

Chunk& SceneBuilder::chunkFor(const BatchKey& key, std::int32_t record) {
  auto& chunks = scene_.batches[key];
  if (chunks.empty() ||
      (chunks.back().distinctRecords >= static_cast<int>(chunkRecords_) && chunks.back().records.back() != record)) {
    // A full chunk is kept as long as it is drawn: without its growth slack. The next one is
    // reserved as large (networks repeat themselves), so it seldom grows or needs fitting.
    if (!chunks.empty()) fit(chunks.back());
    chunks.emplace_back();
    if (chunks.size() > 1) {
      const Chunk& full = chunks[chunks.size() - 2];
      Chunk& next = chunks.back();
      next.points.reserve(full.points.size());
      next.offsets.reserve(full.offsets.size());
      next.connectivity.reserve(full.connectivity.size());
      next.colours.reserve(full.colours.size());
      next.records.reserve(full.records.size());
    }
  }
  return chunks.back();
}

void SceneBuilder::addCell(const BatchKey& key, Chunk& c, const Projected* pts, std::size_t n, bool closed,
                           const Colour& colour, std::int32_t record) {
  if (setup_.recorder) {
    if (key.kind == BatchKind::Lines)
      setup_.recorder->stroke(record, key.view, key.width, colour, pts, n, closed);
    else
      setup_.recorder->polygon(record, key.view, colour, pts, n);
  }
  const auto base = static_cast<std::int64_t>(c.points.size() / 3);
  for (std::size_t i = 0; i < n; ++i) {
    c.points.push_back(pts[i].x);
    c.points.push_back(pts[i].y);
    c.points.push_back(pts[i].z);
    c.connectivity.push_back(base + static_cast<std::int64_t>(i));
  }
  if (closed) c.connectivity.push_back(base);
  c.offsets.push_back(static_cast<std::int64_t>(c.connectivity.size()));
  c.colours.push_back(toByte(colour.red));
  c.colours.push_back(toByte(colour.green));
  c.colours.push_back(toByte(colour.blue));
  if (c.records.empty() || c.records.back() != record) ++c.distinctRecords;
  c.records.push_back(record);
}

void SceneBuilder::addPolyline(const BatchKey& key, std::int32_t record, const std::vector<Projected>& input,
                               int linetype, bool closed, const Colour& colour, float lift) {
  if (input.size() < 2) return;
  std::vector<Projected> pts = input;
  for (auto& p : pts) p.z += lift;
  Chunk& c = chunkFor(key, record);
  const std::span<const double> pattern = dashPattern(linetype);
  if (pattern.empty()) {
    addCell(key, c, pts.data(), pts.size(), closed && pts.size() > 2, colour, record);
    return;
  }
  // Dashes are cut in device pixels along the drawn line (the pattern runs on across
  // vertices), so they look the same whatever the transformation; the zoom divides them.
  scene_.screenSized = true;
  markFixed();
  if (closed) pts.push_back(pts.front());
  std::size_t index = 0;
  double remaining = pattern[0] * setup_.screenScale;
  bool on = true;
  std::vector<Projected> run{pts[0]};
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const Projected a = pts[i - 1], b = pts[i];
    const double length = std::hypot(double(b.x) - a.x, double(b.y) - a.y);
    double at = 0;
    while (length - at > remaining) {
      at += remaining;
      const auto t = static_cast<float>(at / length);
      const Projected q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
      if (on) {
        run.push_back(q);
        addCell(key, c, run.data(), run.size(), false, colour, record);
        run.clear();
      } else {
        run.assign(1, q);
      }
      on = !on;
      index = (index + 1) % pattern.size();
      remaining = pattern[index] * setup_.screenScale;
    }
    remaining -= length - at;
    if (on) run.push_back(b);
  }
  if (on && run.size() >= 2) addCell(key, c, run.data(), run.size(), false, colour, record);
}

void SceneBuilder::addClippedPolyline(const BatchKey& key, std::int32_t record, const Homogeneous* pts, std::size_t n,
                                      int linetype, bool closed, const Colour& colour, float lift) {
  if (n < 2) return;
  closed = closed && n > 2;
  std::size_t first = n;  // a vertex the clipping removes, if any
  for (std::size_t i = 0; i < n && first == n; ++i)
    if (!kept(pts[i])) first = i;
  if (first == n) {  // all kept: the kept region is convex, so the whole polyline is
    projected_.resize(n);
    for (std::size_t i = 0; i < n; ++i) projected_[i] = divide(pts[i]);
    return addPolyline(key, record, projected_, linetype, closed, colour, lift);
  }
  markFixed();  // what the clipping cut away may come back when it moves
  // Cut into the visible runs; a closed one is walked from a removed vertex, so no run wraps.
  const std::size_t start = closed ? first : 0;
  const std::size_t segments = closed ? n : n - 1;
  run_.clear();
  const auto flush = [&] {
    if (run_.size() >= 2) addPolyline(key, record, run_, linetype, false, colour, lift);
    run_.clear();
  };
  for (std::size_t k = 0; k < segments; ++k) {
    const Homogeneous& a = pts[(start + k) % n];
    const Homogeneous& b = pts[(start + k + 1) % n];
    double t0 = 0, t1 = 1;
    if (!clipSegment(a, b, t0, t1)) {
      flush();
      continue;
    }
    if (t0 > 0 || run_.empty()) {
      flush();
      run_.push_back(divide(a + t0 * (b - a)));
    }
    run_.push_back(divide(t1 < 1 ? a + t1 * (b - a) : b));
    if (t1 < 1) flush();
  }
  flush();
}

void SceneBuilder::addClippedTriangles(const BatchKey& key, std::int32_t record, const std::vector<Homogeneous>& pts,
                                       const std::vector<std::int32_t>& triangles, const Colour& colour) {
  if (std::all_of(pts.begin(), pts.end(), [this](const Homogeneous& r) { return kept(r); })) {
    projected_.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) projected_[i] = divide(pts[i]);
    return addTriangles(key, record, projected_, triangles, colour);
  }
  markFixed();  // what the clipping cut away may come back when it moves
  // Sutherland–Hodgman per triangle: the union of the clipped triangles is the clipped area,
  // the odd-even region included, and the element's cached tessellation stays valid.
  clipped_.clear();
  std::vector<std::int32_t> out;
  // A triangle cut by one plane has at most 4 vertices, by k planes at most 3 + k.
  std::vector<Homogeneous>& polygon = trianglePolygon_;
  std::vector<Homogeneous>& next = triangleNext_;
  polygon.resize(3 + planeCount());
  next.resize(3 + planeCount());
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    std::size_t size = 3;
    for (std::size_t k = 0; k < 3; ++k) polygon[k] = pts[static_cast<std::size_t>(triangles[t + k])];
    for (std::size_t plane = 0; plane < planeCount() && size > 0; ++plane) {
      std::size_t inside = 0;
      for (std::size_t i = 0; i < size; ++i) {
        const Homogeneous& a = polygon[i];
        const Homogeneous& b = polygon[(i + 1) % size];
        const double da = distance(plane, a), db = distance(plane, b);
        if (da >= 0) next[inside++] = a;
        if ((da >= 0) != (db >= 0)) next[inside++] = a + (da / (da - db)) * (b - a);
      }
      size = inside;
      polygon.swap(next);
    }
    if (size < 3) continue;
    const auto base = static_cast<std::int32_t>(clipped_.size());
    clipped_.insert(clipped_.end(), polygon.begin(), polygon.begin() + static_cast<std::ptrdiff_t>(size));
    for (std::size_t k = 1; k + 1 < size; ++k) {  // a fan: the clipped polygon is convex
      out.push_back(base);
      out.push_back(base + static_cast<std::int32_t>(k));
      out.push_back(base + static_cast<std::int32_t>(k + 1));
    }
  }
  projected_.resize(clipped_.size());
  for (std::size_t i = 0; i < clipped_.size(); ++i) projected_[i] = divide(clipped_[i]);
  addTriangles(key, record, projected_, out, colour);
}

void SceneBuilder::addTriangles(const BatchKey& key, std::int32_t record, const std::vector<Projected>& pts,
                                const std::vector<std::int32_t>& triangles, const Colour& colour) {
  if (triangles.empty()) return;
  if (setup_.recorder && recordTriangles_)
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
      const Projected corners[3] = {pts[static_cast<std::size_t>(triangles[t])],
                                    pts[static_cast<std::size_t>(triangles[t + 1])],
                                    pts[static_cast<std::size_t>(triangles[t + 2])]};
      setup_.recorder->polygon(record, key.view, colour, corners, 3);
    }
  Chunk& c = chunkFor(key, record);
  const auto base = static_cast<std::int64_t>(c.points.size() / 3);
  for (const Projected& p : pts) {
    c.points.push_back(p.x);
    c.points.push_back(p.y);
    c.points.push_back(p.z);
  }
  const std::uint8_t rgb[3] = {toByte(colour.red), toByte(colour.green), toByte(colour.blue)};
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3) {
    for (int k = 0; k < 3; ++k) c.connectivity.push_back(base + triangles[t + static_cast<std::size_t>(k)]);
    c.offsets.push_back(static_cast<std::int64_t>(c.connectivity.size()));
    c.colours.insert(c.colours.end(), rgb, rgb + 3);
    if (c.records.empty() || c.records.back() != record) ++c.distinctRecords;
    c.records.push_back(record);
  }
}

void SceneBuilder::addMarkers(std::int32_t record, const Matrix4& m, const std::vector<Point3>& points,
                              const TraversalState& s, const Colour& colour) {
  scene_.screenSized = true;
  int type = s.markerType;
  if (type < 1 || type > 5) type = 3;  // ISO: an unavailable marker type is drawn as type 3
  const double h = markerPixels(s.markerSizeScaleFactor) * setup_.screenScale / 2;
  const BatchKey lines{BatchKind::Lines, 1.0f, s.viewIndex};
  const BatchKey fills{BatchKind::Triangles, 1.0f, s.viewIndex};
  for (const Point3& p : points) {
    const Homogeneous r = m * Homogeneous(p, 1.0);
    if (!finite(r) || !kept(r)) continue;  // each marker on its own: behind the eye, dropped
    const Projected c = divide(r);
    const auto fx = [&](double dx) { return static_cast<float>(c.x + dx); };
    const auto fy = [&](double dy) { return static_cast<float>(c.y + dy); };
    const float z = c.z + lineLift;
    auto segment = [&](double x0, double y0, double x1, double y1) {
      const Projected seg[2] = {{fx(x0), fy(y0), z}, {fx(x1), fy(y1), z}};
      addCell(lines, chunkFor(lines, record), seg, 2, false, colour, record);
    };
    switch (type) {
      case 1: {  // the smallest displayable dot: a fixed square, whatever the scale factor
        const double d = dotHalfSize * setup_.screenScale;
        const std::vector<Projected> quad{
            {fx(-d), fy(-d), z}, {fx(d), fy(-d), z}, {fx(d), fy(d), z}, {fx(-d), fy(d), z}};
        addTriangles(fills, record, quad, {0, 1, 2, 0, 2, 3}, colour);
        break;
      }
      case 2:
        segment(-h, 0, h, 0);
        segment(0, -h, 0, h);
        break;
      case 3: {
        segment(-h, 0, h, 0);
        segment(0, -h, 0, h);
        const double d = h * std::numbers::sqrt2 / 2;
        segment(-d, -d, d, d);
        segment(-d, d, d, -d);
        break;
      }
      case 4: {
        std::vector<Projected> circle;
        for (int k = 0; k < 24; ++k) {
          const double a = 2 * std::numbers::pi * k / 24;
          circle.push_back({fx(h * std::cos(a)), fy(h * std::sin(a)), z});
        }
        addCell(lines, chunkFor(lines, record), circle.data(), circle.size(), true, colour, record);
        break;
      }
      default:
        segment(-h, -h, h, h);
        segment(-h, h, h, -h);
        break;
    }
  }
}

void SceneBuilder::addFill(std::int32_t record, const Element& e, const Matrix4& m,
                           const std::vector<std::vector<Point3>>& sets, const TraversalState& s, bool highlight) {
  const Workstation& ws = *setup_.workstation;
  const bool edges = s.edgeFlag == EdgeFlag::On;
  if (s.interiorStyle == InteriorStyle::Empty && !edges) return;
  // The contours before the divide, one after the other (the triangulation's first vertices).
  homogeneous_.clear();
  for (const auto& set : sets)
    for (const Point3& p : set) {
      homogeneous_.push_back(m * Homogeneous(p, 1.0));
      if (!finite(homogeneous_.back())) return markFixed();
    }
  const auto eachContour = [&](const auto& draw) {
    std::size_t base = 0;
    for (const auto& set : sets) {
      draw(homogeneous_.data() + base, set.size());
      base += set.size();
    }
  };
  const Colour interior = highlight ? setup_.highlight : ws.realizedColour(s.interiorColourIndex);
  switch (s.interiorStyle) {
    case InteriorStyle::Empty:
      break;
    case InteriorStyle::Hollow:  // the boundary, in the interior colour, under any edge
      eachContour([&](const Homogeneous* pts, std::size_t n) {
        addClippedPolyline({BatchKind::Lines, 1.0f, s.viewIndex}, record, pts, n, 1, true, interior, boundaryLift);
      });
      break;
    case InteriorStyle::Hatch:
      addHatch(record, sets, s, interior);
      break;
    case InteriorStyle::Pattern:
      addPattern(record, e, m, sets, s, highlight);
      break;
    default: {  // SOLID
      const auto& tri = cache_.triangulate(&e, sets);
      for (std::size_t i = homogeneous_.size(); i < tri.vertices.size(); ++i) {
        homogeneous_.push_back(m * Homogeneous(tri.vertices[i], 1.0));
        if (!finite(homogeneous_.back())) return markFixed();
      }
      if (setup_.recorder) recordArea(record, s.viewIndex, homogeneous_.data(), contourSizes(sets), interior);
      recordTriangles_ = !setup_.recorder;  // vector output has the area as one even-odd path
      addClippedTriangles({BatchKind::Triangles, 1.0f, s.viewIndex}, record, homogeneous_, tri.triangles, interior);
      recordTriangles_ = true;
    }
  }
  if (edges) {
    const Colour edge = highlight ? setup_.highlight : ws.realizedColour(s.edgeColourIndex);
    const auto width = static_cast<float>(linePixels(s.edgewidthScaleFactor));
    eachContour([&](const Homogeneous* pts, std::size_t n) {
      addClippedPolyline({BatchKind::Lines, width, s.viewIndex}, record, pts, n, s.edgetype, true, edge, lineLift);
    });
  }
}

std::vector<double> hatchAngles(int index) {
  constexpr double quarter = std::numbers::pi / 4;
  switch (index) {
    case 2:
      return {2 * quarter};
    case 3:
      return {quarter};
    case 4:
      return {-quarter};
    case 5:
      return {0.0, 2 * quarter};
    case 6:
      return {quarter, -quarter};
    default:
      return {0.0};  // 1, and any style this workstation lacks
  }
}

void SceneBuilder::addHatch(std::int32_t record, const std::vector<std::vector<Point3>>& sets, const TraversalState& s,
                            const Colour& colour) {
  // Each contour clipped at the planes before the divide (clipping every contour of an area by
  // one half-space keeps its odd-even region there), then in device pixels.
  std::vector<std::vector<Point2>> contours;
  std::vector<std::vector<Point3>> device;
  std::vector<Homogeneous> polygon, next;
  std::size_t base = 0;
  for (const auto& set : sets) {
    polygon.assign(homogeneous_.begin() + static_cast<std::ptrdiff_t>(base),
                   homogeneous_.begin() + static_cast<std::ptrdiff_t>(base + set.size()));
    base += set.size();
    clipContour(polygon, next);
    if (polygon.size() < 3) continue;
    auto& c2 = contours.emplace_back();
    auto& c3 = device.emplace_back();
    for (const Homogeneous& r : polygon) {
      c3.emplace_back(r.x / r.w, r.y / r.w, r.z / r.w);
      c2.emplace_back(c3.back().x, c3.back().y);
    }
  }
  if (contours.empty()) return;
  // The area's plane in device space (a projection maps planes to planes): z = z0 + gx·x + gy·y.
  const Vector3 n = geometry::areaNormal(device);
  if (!(std::abs(n.z) > 1e-9 * glm::length(n))) return;  // seen edge-on: no interior to hatch
  const Point3 origin = device.front().front();
  const double gx = -n.x / n.z, gy = -n.y / n.z;
  const auto depth = [&](const Point2& p) { return origin.z + gx * (p.x - origin.x) + gy * (p.y - origin.y); };

  scene_.screenSized = true;  // the spacing is in screen pixels
  markFixed();
  const ClipBox& box = viewDevice(s.viewIndex).box;
  const geometry::Box2 window{Point2(box.min[0], box.min[1]), Point2(box.max[0], box.max[1])};
  const BatchKey key{BatchKind::Lines, 1.0f, s.viewIndex};
  std::vector<Projected> line(2);
  const double diagonal = std::hypot(box.max[0] - box.min[0], box.max[1] - box.min[1]);
  const double spacing = std::max(hatchSpacing * setup_.screenScale, diagonal / maxHatchLines);
  for (const double angle : hatchAngles(s.interiorStyleIndex))
    for (const geometry::Segment2& seg : geometry::hatchSegments(contours, {angle, spacing}, window)) {
      const auto at = [&](const Point2& p) {
        return Projected{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(depthOf(depth(p)))};
      };
      line[0] = at(seg.a);
      line[1] = at(seg.b);
      // Lifted as a HOLLOW boundary is: over a coincident fill, under an edge drawn on it.
      addPolyline(key, record, line, 1, false, colour, boundaryLift);
    }
}

void SceneBuilder::addPattern(std::int32_t record, const Element& e, const Matrix4& m,
                              const std::vector<std::vector<Point3>>& sets, const TraversalState& s, bool highlight) {
  const Workstation& ws = *setup_.workstation;
  const PatternRepresentation& pattern = ws.realizedPattern(s.interiorStyleIndex);
  const BatchKey key{BatchKind::Triangles, 1.0f, s.viewIndex};
  const auto& tri = cache_.triangulate(&e, sets);
  if (tri.triangles.empty()) return;
  const auto colourOf = [&](int index) { return highlight ? setup_.highlight : ws.realizedColour(index); };
  const auto fillSolid = [&](const Colour& colour) {  // the area's own triangles, in one colour
    std::vector<Homogeneous> pts;
    if (!transform(m, tri.vertices, pts)) return markFixed();
    addClippedTriangles(key, record, pts, tri.triangles, colour);
  };
  const auto average = [&] {
    Colour sum;
    for (int index : pattern.colours) {
      const Colour c = colourOf(index);
      sum.red += c.red;
      sum.green += c.green;
      sum.blue += c.blue;
    }
    const double n = static_cast<double>(pattern.colours.size());
    return Colour{sum.red / n, sum.green / n, sum.blue / n};
  };

  // The pattern box in modelling coordinates: anchored at the reference point, its sides along
  // the reference vectors as long as the pattern size, projected along the area's normal onto
  // its plane; one cell is a 1/dx by 1/dy part of it.
  Vector3 normal = geometry::areaNormal(sets);
  const Point3 onPlane = tri.vertices.front();
  const Vector3 u = s.patternReferenceVectors[0], v = s.patternReferenceVectors[1];
  const double nl = glm::length(normal), ul = glm::length(u), vl = glm::length(v);
  if (!(nl > 0) || !(ul > 0) || !(vl > 0)) return fillSolid(average());
  normal /= nl;
  const auto inPlane = [&](const Vector3& d) { return d - glm::dot(d, normal) * normal; };
  const Point3 origin = s.patternReferencePoint - glm::dot(s.patternReferencePoint - onPlane, normal) * normal;
  const Vector3 a = inPlane(u * (s.patternSize.x / ul)) / static_cast<double>(pattern.dx);
  const Vector3 b = inPlane(v * (s.patternSize.y / vl)) / static_cast<double>(pattern.dy);
  // Grid coordinates of a point of the plane through the dual basis of (a, b).
  const double aa = glm::dot(a, a), ab = glm::dot(a, b), bb = glm::dot(b, b);
  const double det = aa * bb - ab * ab;
  if (!(det > 1e-12 * aa * bb) || !std::isfinite(det)) return fillSolid(average());  // cells of no area
  const auto grid = [&](const Point3& p) {
    const Vector3 d = p - origin;
    const double da = glm::dot(d, a), db = glm::dot(d, b);
    return Point2((bb * da - ab * db) / det, (aa * db - ab * da) / det);
  };
  std::vector<Point2> gridded;
  gridded.reserve(tri.vertices.size());
  for (const Point3& p : tri.vertices) gridded.push_back(grid(p));
  double cells = 0;
  for (std::size_t t = 0; t + 2 < tri.triangles.size(); t += 3)
    cells += geometry::gridCellsCovered({gridded[static_cast<std::size_t>(tri.triangles[t])],
                                         gridded[static_cast<std::size_t>(tri.triangles[t + 1])],
                                         gridded[static_cast<std::size_t>(tri.triangles[t + 2])]});
  if (!(cells <= maxPatternCells)) return fillSolid(average());

  // Each piece goes, fanned, into the triangles of its cell's colour index.
  struct Pieces {
    std::vector<Homogeneous> points;
    std::vector<std::int32_t> triangles;
  };
  std::map<int, Pieces> byColour;
  std::vector<geometry::GridPiece> pieces;
  for (std::size_t t = 0; t + 2 < tri.triangles.size(); t += 3) {
    pieces.clear();
    geometry::clipTriangleToGrid(
        {gridded[static_cast<std::size_t>(tri.triangles[t])], gridded[static_cast<std::size_t>(tri.triangles[t + 1])],
         gridded[static_cast<std::size_t>(tri.triangles[t + 2])]},
        pieces);
    for (const geometry::GridPiece& piece : pieces) {
      const auto column = static_cast<int>(((piece.column % pattern.dx) + pattern.dx) % pattern.dx);
      const auto row = static_cast<int>(((piece.row % pattern.dy) + pattern.dy) % pattern.dy);
      Pieces& out = byColour[pattern.colours[static_cast<std::size_t>(row * pattern.dx + column)]];
      const auto first = static_cast<std::int32_t>(out.points.size());
      for (const Point2& q : piece.polygon) {
        out.points.push_back(m * Homogeneous(origin + q.x * a + q.y * b, 1.0));
        if (!finite(out.points.back())) return markFixed();
      }
      for (std::size_t k = 1; k + 1 < piece.polygon.size(); ++k) {
        out.triangles.push_back(first);
        out.triangles.push_back(first + static_cast<std::int32_t>(k));
        out.triangles.push_back(first + static_cast<std::int32_t>(k + 1));
      }
    }
  }
  for (const auto& [index, p] : byColour) addClippedTriangles(key, record, p.points, p.triangles, colourOf(index));
}

void SceneBuilder::addCells(std::int32_t record, const Matrix4& m, const CellParallelogram& paral,
                            const ColourIndexArray& colours, const TraversalState& s, bool highlight) {
  const Workstation& ws = *setup_.workstation;
  if (colours.dx < 1 || colours.dy < 1) return;  // an empty array draws nothing
  // The grid's corners once; each colour index gets the triangles of its cells.
  const auto columns = static_cast<std::size_t>(colours.dx) + 1;
  std::vector<Homogeneous> grid;
  grid.reserve(columns * (static_cast<std::size_t>(colours.dy) + 1));
  for (int row = 0; row <= colours.dy; ++row)
    for (int column = 0; column <= colours.dx; ++column) {
      grid.push_back(m * Homogeneous(paral.corner(colours, column, row), 1.0));
      if (!finite(grid.back())) return markFixed();
    }
  std::map<int, std::vector<std::int32_t>> byColour;
  for (int row = 0; row < colours.dy; ++row)
    for (int column = 0; column < colours.dx; ++column) {
      const auto at = [&](int c, int r) {
        return static_cast<std::int32_t>(static_cast<std::size_t>(r) * columns + static_cast<std::size_t>(c));
      };
      auto& t = byColour[colours.at(column, row)];
      t.insert(t.end(), {at(column, row), at(column + 1, row), at(column + 1, row + 1), at(column, row),
                         at(column + 1, row + 1), at(column, row + 1)});
    }
  const BatchKey key{BatchKind::Triangles, 1.0f, s.viewIndex};
  std::vector<Homogeneous> pts;
  std::vector<std::int32_t> triangles;
  for (const auto& [index, gridTriangles] : byColour) {
    // Only the corners this colour's cells use: the batch copies every point it is given.
    pts.clear();
    triangles.clear();
    std::map<std::int32_t, std::int32_t> renumbered;
    for (const std::int32_t g : gridTriangles) {
      const auto [it, added] = renumbered.emplace(g, static_cast<std::int32_t>(pts.size()));
      if (added) pts.push_back(grid[static_cast<std::size_t>(g)]);
      triangles.push_back(it->second);
    }
    addClippedTriangles(key, record, pts, triangles, highlight ? setup_.highlight : ws.realizedColour(index));
  }
}

void SceneBuilder::addText(std::int32_t record, const Matrix4& m, const Point3& position, const Vector3& d1,
                           const Vector3& d2, const std::string& text, const TraversalState& s, const Colour& colour) {
  markFixed();  // precision decides against the clip box in device pixels what is drawn
  // The text plane: e1 along the first direction vector, e2 its orthogonal part of the second.
  const double l1 = glm::length(d1);
  if (l1 < 1e-300) return;
  const Vector3 e1 = d1 / l1;
  Vector3 e2 = d2 - glm::dot(d2, e1) * e1;
  if (glm::length(e2) < 1e-300) return;
  e2 = glm::normalize(e2);
  Vector2 up = s.characterUpVector;
  up = glm::length(up) > 1e-300 ? glm::normalize(up) : Vector2(0, 1);
  const Vector2 base(up.y, -up.x);
  // This workstation uses the magnitudes of the height and the expansion factor.
  const double height = std::abs(s.characterHeight);
  const double expansion = std::abs(s.characterExpansionFactor);
  const double spacing = s.characterSpacing;  // in character heights, so in glyph units
  FontLibrary& fonts = cache_.fonts();
  const int font = fonts.resolve(s.textFont);
  const std::u32string chars = decodeUtf8(text);
  if (chars.empty()) return;

  const TextLayout layout = layoutText(fonts, font, chars, expansion, spacing, s.textPath, s.textAlignment);
  const FontLines& lines = layout.lines;
  const double ax = layout.alignX, ay = layout.alignY;

  // Precision decides how text is clipped (see docs/vtk.md): STRING draws a string only when its
  // text position is inside the clip limits, CHAR only the characters whose bodies are wholly
  // inside; every precision is then clipped exactly, as other primitives are.
  const ClipBox& box = viewDevice(s.viewIndex).box;
  const auto inside = [&box](const Projected& p) {
    return p.x >= box.min[0] && p.x <= box.max[0] && p.y >= box.min[1] && p.y <= box.max[1] && p.z >= box.min[2] &&
           p.z <= box.max[2];
  };
  const auto toWorld = [&](double x, double y) {
    const Vector2 q = ((x - ax) * base + (y - ay) * up) * height;
    return position + q.x * e1 + q.y * e2;
  };
  if (s.textPrecision == TextPrecision::String) {
    Projected at{};
    if (!project(m, position, at) || !inside(at)) return;
  }
  const BatchKey key{BatchKind::Triangles, 1.0f, s.viewIndex};
  std::vector<Projected> pts;
  const bool asText = setup_.recorder && font > 0;  // vector output: the characters as text
  for (const TextLayout::Placed& c : layout.placed) {
    const FontGlyph& g = *c.glyph;
    if (g.triangles.empty() && !asText) continue;  // a space
    if (s.textPrecision == TextPrecision::Char) {
      const double w = g.advance * expansion;
      bool whole = true;
      const std::pair<double, double> corners[4] = {
          {0.0, lines.bottom}, {w, lines.bottom}, {w, lines.top}, {0.0, lines.top}};
      for (const auto& [x, y] : corners) {
        Projected corner{};
        whole = whole && project(m, toWorld(c.x + x, c.y + y), corner) && inside(corner);
      }
      if (!whole) continue;
    }
    if (asText) {
      const Point3 origin = toWorld(c.x, c.y);
      recordGlyph(record, s.viewIndex, colour, font, c.codePoint, m, origin, toWorld(c.x + expansion, c.y) - origin,
                  toWorld(c.x, c.y + 1) - origin, {g.advance / 2, lines.half});
    }
    if (g.triangles.empty()) continue;  // a space
    pts.resize(g.points.size());
    bool ok = true;
    for (std::size_t k = 0; k < g.points.size() && ok; ++k)
      ok = project(m, toWorld(c.x + g.points[k].x * expansion, c.y + g.points[k].y), pts[k]);
    if (!ok) continue;
    for (auto& p : pts) p.z += lineLift;  // text lies on what it labels, like an edge
    recordTriangles_ = !asText;
    addTriangles(key, record, pts, g.triangles, colour);
    recordTriangles_ = true;
  }
}

void SceneBuilder::recordArea(std::int32_t record, int view, const Homogeneous* pts,
                              const std::vector<std::size_t>& sizes, const Colour& colour) {
  setup_.recorder->beginArea(record, view, colour);
  std::vector<Homogeneous> polygon, next;
  for (const std::size_t n : sizes) {
    polygon.assign(pts, pts + n);
    pts += n;
    clipContour(polygon, next);
    if (polygon.size() < 3) continue;
    std::vector<DevicePoint> contour;
    contour.reserve(polygon.size());
    for (const Homogeneous& r : polygon) contour.push_back({r.x / r.w, r.y / r.w, depthOf(r.z / r.w)});
    setup_.recorder->areaContour(std::move(contour));
  }
}

void SceneBuilder::recordGlyph(std::int32_t record, int view, const Colour& colour, int font, char32_t codePoint,
                               const Matrix4& m, const Point3& origin, const Vector3& base, const Vector3& up,
                               const Vector2& centre) {
  const Point3 middle = origin + centre.x * base + centre.y * up;
  const Homogeneous r = m * Homogeneous(middle, 1.0);
  if (!finite(r) || !kept(r)) return;  // the glyph's centre decides at the eye and the front plane
  // The local affine approximation at the centre of the glyph's body (exact without
  // perspective): the device images of the glyph's unit vectors, by a difference quotient.
  const DevicePoint at{r.x / r.w, r.y / r.w, r.z / r.w};
  VectorGlyph g;
  g.codePoint = codePoint;
  constexpr double step = 1e-3;
  const auto derivative = [&](const Vector3& d, double out[2]) {
    const Homogeneous q = m * Homogeneous(middle + step * d, 1.0);
    out[0] = (q.x / q.w - at.x) / step;
    out[1] = (q.y / q.w - at.y) / step;
  };
  derivative(base, g.base);
  derivative(up, g.up);
  g.origin = {at.x - centre.x * g.base[0] - centre.y * g.up[0], at.y - centre.x * g.base[1] - centre.y * g.up[1],
              depthOf(at.z) + lineLift};
  setup_.recorder->glyph(record, view, colour, font, g);
}

void SceneBuilder::addAnnotation(std::int32_t record, const Point3& referencePoint, const Vector3& offset,
                                 const std::string& text, const TraversalState& s, const Colour& colour) {
  markFixed();  // drawn flat in NPC: faces the viewer whatever the transformation
  // Modelling clipping takes or leaves the annotation whole, by its reference point; the text
  // drawn flat in NPC is not cut by the volume.
  if (!modelPlanes_.empty()) {
    const Homogeneous at = viewDevice(s.viewIndex).matrix * s.composite() * Homogeneous(referencePoint, 1.0);
    for (const glm::dvec4& plane : modelPlanes_)
      if (!(glm::dot(plane, at) >= 0)) return;
    modelPlanes_.clear();
  }
  // The reference point goes through the modelling and viewing transformations to NPC; the
  // annotation is drawn flat in NPC from there plus the offset, so it faces the viewer and keeps
  // its NPC size however the structure is transformed. Its reference point clipped: not drawn.
  const ViewRepresentation3& v = setup_.workstation->view(s.viewIndex);
  const glm::dvec4 r = v.mapping * v.orientation * s.composite() * glm::dvec4(referencePoint, 1.0);
  if (!(r.w > 1e-12)) return;
  const Point3 npc(r.x / r.w, r.y / r.w, r.z / r.w);
  const ClipBox& box = viewDevice(s.viewIndex).box;
  Projected from{};
  if (!project(device_, npc, from)) return;
  for (int i = 0; i < 3; ++i) {
    const double c = i == 0 ? from.x : i == 1 ? from.y : from.z;
    if (c < box.min[i] || c > box.max[i]) return;
  }
  const Point3 annotationPoint = npc + offset;
  TraversalState a = s;  // the annotation text attributes in place of the text ones
  a.characterHeight = s.annotationCharacterHeight;
  a.characterUpVector = s.annotationCharacterUpVector;
  a.textPath = s.annotationTextPath;
  a.textAlignment = s.annotationTextAlignment;
  addText(record, device_, annotationPoint, Vector3(1, 0, 0), Vector3(0, 1, 0), text, a, colour);
  Projected to{};
  if (s.annotationStyle == 2 && project(device_, annotationPoint, to))  // a lead line
    addPolyline({BatchKind::Lines, 1.0f, s.viewIndex}, record, {from, to}, 1, false, colour, lineLift);
}

namespace {
/// How far a GDP's chords may stray from its conic, in device pixels.
constexpr double gdpTolerance = 0.25;

/// The conic's largest semi-axis on the device (pixels), bounded above by the lengths of its two
/// semi-axes' images at the centre (exact for affine maps; at the centre under a perspective).
double deviceRadius(const Matrix4& m, const GdpConic& c) {
  const glm::dvec4 h = m * glm::dvec4(c.centre, 1.0);
  const glm::dvec4 hu = m * glm::dvec4(c.centre + c.u, 1.0);
  const glm::dvec4 hv = m * glm::dvec4(c.centre + c.v, 1.0);
  if (!(h.w > 0) || !(hu.w > 0) || !(hv.w > 0)) return 4096.0;  // behind the eye: the finest allowed
  const glm::dvec2 o = glm::dvec2(h) / h.w;
  const double u = glm::length(glm::dvec2(hu) / hu.w - o);
  const double v = glm::length(glm::dvec2(hv) / hv.w - o);
  const double r = std::sqrt(u * u + v * v);
  return std::isfinite(r) ? r : 4096.0;
}
}  // namespace

void SceneBuilder::primitive(const TraversalContext& at, const Element& e, const TraversalState& state) {
  if (++work_ > maxWork) return stopTraversal();
  const Workstation& ws = *setup_.workstation;
  std::optional<TraversalState> bundled;
  const TraversalState& s = drawnState(state, ws.bundleTables(), bundled);  // BUNDLED aspects from its bundles
  if (ws.invisibilityFilter().eligible(s.nameSet)) return;                  // invisible: not drawn, not pickable
  const auto echoed = [&] {  // the picked instance: the same structure, pick id and element at every level
    const PickPath& p = *setup_.echo;
    if (p.size() != at.path.size()) return false;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p[i].structure != at.path[i].structure || p[i].element != at.path[i].element ||
          p[i].pickIdentifier != at.path[i].pickIdentifier)
        return false;
    return true;
  };
  const bool highlight = ws.highlightingFilter().eligible(s.nameSet) || (setup_.echo && echoed());
  const ViewDevice& view = viewDevice(s.viewIndex);
  const Matrix4 m = view.matrix * s.composite();
  front_ = view.front;
  setModelPlanes(s, view);
  setHlhsr(s, view);
  const std::int32_t record = addRecord(at, s);
  // A moved transformation can move the primitive and its volume apart: drawn again, not moved.
  // (The back plane is the one plane of a primitive at a depth of its own: in its view.)
  if (flat_) scene_.fixed.back() = ownDepth;
  if (modelPlanes_.size() > (flat_ ? 1u : 0u)) markFixed();
  if (setup_.recordMatrices) scene_.matrices.push_back(m);
  const auto colourOf = [&](int index) { return highlight ? setup_.highlight : ws.realizedColour(index); };
  const auto polyline = [&](const std::vector<Point3>& points) {
    if (!transform(m, points, homogeneous_)) return markFixed();
    const auto width = static_cast<float>(linePixels(s.linewidthScaleFactor));
    addClippedPolyline({BatchKind::Lines, width, s.viewIndex}, record, homogeneous_.data(), homogeneous_.size(),
                       s.linetype, false, colourOf(s.polylineColourIndex), lineLift);
  };
  const auto lift = [](const auto& points2) {
    std::vector<Point3> out;
    out.reserve(points2.size());
    for (const Point2& p : points2) out.emplace_back(p.x, p.y, 0.0);
    return out;
  };
  visitPrimitive(e, [&](const auto& p) {
    using T = std::decay_t<decltype(p)>;
    if constexpr (std::is_same_v<T, Polyline3>) {
      polyline(p.points);
    } else if constexpr (std::is_same_v<T, Polyline>) {
      polyline(lift(p.points));
    } else if constexpr (std::is_same_v<T, Polymarker3>) {
      markFixed();
      addMarkers(record, m, p.points, s, colourOf(s.polymarkerColourIndex));
    } else if constexpr (std::is_same_v<T, Polymarker>) {
      markFixed();
      addMarkers(record, m, lift(p.points), s, colourOf(s.polymarkerColourIndex));
    } else if constexpr (std::is_same_v<T, FillArea3>) {
      addFill(record, e, m, {p.points}, s, highlight);
    } else if constexpr (std::is_same_v<T, FillArea>) {
      addFill(record, e, m, {lift(p.points)}, s, highlight);
    } else if constexpr (std::is_same_v<T, FillAreaSet3>) {
      addFill(record, e, m, p.sets, s, highlight);
    } else if constexpr (std::is_same_v<T, FillAreaSet>) {
      std::vector<std::vector<Point3>> sets;
      for (const auto& set : p.sets) sets.push_back(lift(set));
      addFill(record, e, m, sets, s, highlight);
    } else if constexpr (std::is_same_v<T, Text3>) {
      addText(record, m, p.position, p.directions[0], p.directions[1], p.text, s, colourOf(s.textColourIndex));
    } else if constexpr (std::is_same_v<T, Text>) {
      addText(record, m, Point3(p.position, 0.0), Vector3(1, 0, 0), Vector3(0, 1, 0), p.text, s,
              colourOf(s.textColourIndex));
    } else if constexpr (std::is_same_v<T, AnnotationText3>) {
      addAnnotation(record, p.referencePoint, p.offset, p.text, s, colourOf(s.textColourIndex));
    } else if constexpr (std::is_same_v<T, AnnotationText>) {
      addAnnotation(record, Point3(p.referencePoint, 0.0), Vector3(p.offset, 0.0), p.text, s,
                    colourOf(s.textColourIndex));
    } else if constexpr (std::is_same_v<T, CellArray3> || std::is_same_v<T, CellArray>) {
      addCells(record, m, cellParallelogram(p), p.colours, s, highlight);
    } else if constexpr (std::is_same_v<T, GeneralizedDrawingPrimitive3> ||
                         std::is_same_v<T, GeneralizedDrawingPrimitive>) {
      // The chords follow the size on the device: drawn again, not moved, when a transformation changes.
      markFixed();
      const std::optional<GdpConic> c = gdpConic(p);
      if (!c) return;  // stored, not drawn: not a registered GDP, or not its registered form
      const std::vector<Point3> outline = gdpOutline(*c, gdpSegments(*c, deviceRadius(m, *c), gdpTolerance));
      if (c->area)
        addFill(record, e, m, {outline}, s, highlight);
      else
        polyline(outline);
    } else {
      static_assert(alwaysFalse<T>, "the VTK workstation draws every output primitive");
    }
  });
}

namespace {

/// The traversal moveScene needs: the MC → device matrix of every record the builder would
/// make, in the builder's order (it skips the invisible primitives as the builder does).
class MatrixTracker : public TraversalObserver {
 public:
  MatrixTracker(const RootScene& scene, const DeviceSetup& setup)
      : scene_(scene), ws_(*setup.workstation), device_(deviceTransform(ws_, setup.width, setup.height)) {
    matrices.reserve(scene.records.size());
  }
  TraversalEvents wantedEvents() const override { return TraversalEvents::Executes | TraversalEvents::Primitives; }
  void execute(const TraversalContext&, StructureId, const TraversalState&) override {
    if (++work_ > SceneBuilder::maxWork) fail();
  }
  void primitive(const TraversalContext& at, const Element&, const TraversalState& s) override {
    if (++work_ > SceneBuilder::maxWork) return fail();
    if (ws_.invisibilityFilter().eligible(s.nameSet)) return;
    const std::size_t r = matrices.size();
    if (r >= scene_.records.size() || scene_.records[r].structure != at.structure ||
        scene_.records[r].element != at.element)
      return fail();  // not the network the scene was built from
    auto it = views_.find(s.viewIndex);
    if (it == views_.end()) it = views_.emplace(s.viewIndex, viewDeviceMatrix(ws_, s.viewIndex, device_)).first;
    matrices.push_back(it->second * s.composite());
  }
  std::vector<Matrix4> matrices;
  bool failed = false;

 private:
  void fail() {
    failed = true;
    stopTraversal();
  }
  const RootScene& scene_;
  const Workstation& ws_;
  Matrix4 device_;
  std::map<int, Matrix4> views_;
  std::uint64_t work_ = 0;
};

double largest(const Matrix4& m) {
  double l = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) l = std::max(l, std::abs(m[c][r]));
  return l;
}

/// Equal up to rounding: both matrices went through the same few products.
bool close(const Matrix4& a, const Matrix4& b) {
  const double tolerance = 1e-10 * (1 + std::max(largest(a), largest(b)));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!(std::abs(a[c][r] - b[c][r]) <= tolerance)) return false;
  return true;
}

/// The device matrix D with now = D · before, if it is one a chunk may be moved by: finite,
/// affine (w stays 1, so the clipping before the divide is unchanged) and keeping the z axis
/// (the painter's-order lifts are along device z and must stay there).
std::optional<Matrix4> movement(const Matrix4& before, const Matrix4& now) {
  const Matrix4 d = now * glm::inverse(before);
  if (!std::isfinite(largest(d)) || !close(d * before, now)) return std::nullopt;  // singular
  const double tolerance = 1e-12 * (1 + largest(d));
  if (std::abs(d[0][3]) > tolerance || std::abs(d[1][3]) > tolerance || std::abs(d[2][3]) > tolerance ||
      std::abs(d[3][3] - 1) > tolerance)
    return std::nullopt;  // projective
  if (std::abs(d[2][0]) > tolerance || std::abs(d[2][1]) > tolerance || !(d[2][2] > 0))
    return std::nullopt;  // turns device z into x or y, or flips it
  return d;
}

/// D leaves device z as it is: what a primitive at a depth of its own (HLHSR) may be moved by.
bool keepsDepth(const Matrix4& d) {
  const double tolerance = 1e-12 * (1 + largest(d));
  return std::abs(d[0][2]) <= tolerance && std::abs(d[1][2]) <= tolerance && std::abs(d[2][2] - 1) <= tolerance &&
         std::abs(d[3][2]) <= tolerance;
}

}  // namespace

bool moveScene(RootScene& scene, const StructureStore& store, StructureId root, const DeviceSetup& setup,
               std::vector<MovedChunk>& moved) {
  moved.clear();
  if (scene.records.empty() || scene.matrices.size() != scene.records.size()) return false;
  MatrixTracker tracker(scene, setup);
  Traverser(store).traverse(root, tracker);
  if (tracker.failed || tracker.matrices.size() != scene.records.size()) return false;
  const std::vector<Matrix4>& now = tracker.matrices;
  const std::size_t n = now.size();
  // A record that moved must be movable: a fixed one may draw differently (or at all) now.
  std::vector<std::uint8_t> still(n);
  for (std::size_t r = 0; r < n; ++r) {
    still[r] = close(now[r], scene.matrices[r]) ? 1 : 0;
    if (!still[r] && scene.fixed[r] == 1) return false;
  }
  std::vector<std::pair<MovedChunk, Matrix4>> plan;
  for (const auto& [key, chunks] : scene.batches)
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      const Chunk& c = chunks[i];
      const auto recordOf = [&](std::size_t cell) { return static_cast<std::size_t>(c.records[cell]); };
      bool any = false;
      for (std::size_t cell = 0; cell < c.cells() && !any; ++cell) any = !still[recordOf(cell)];
      if (!any) continue;
      // One D for the chunk, from its first record; every other record must agree.
      const std::size_t first = recordOf(0);
      const std::optional<Matrix4> d = movement(scene.matrices[first], now[first]);
      if (!d) return false;
      for (std::size_t cell = 0; cell < c.cells(); ++cell) {
        const std::size_t r = recordOf(cell);
        if ((cell == 0 || r != recordOf(cell - 1)) && !close(now[r], *d * scene.matrices[r])) return false;
        if (scene.fixed[r] == ownDepth && !keepsDepth(*d)) return false;
      }
      plan.push_back({MovedChunk{key, i}, *d * c.placement});
    }
  for (const auto& [chunk, placement] : plan) {
    scene.batches[chunk.key][chunk.index].placement = placement;
    moved.push_back(chunk);
  }
  scene.matrices = std::move(tracker.matrices);
  return true;
}

}  // namespace phigs::vtk::detail
