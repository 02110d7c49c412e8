#include <phigs/spatial_search.hpp>

#include <phigs/gdp.hpp>

#include <phigs/traverser.hpp>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace phigs {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

std::optional<Point3> toWorld(const Matrix4& c, const Point3& p) {
  const glm::dvec4 r = c * glm::dvec4(p, 1.0);
  if (!(std::abs(r.w) > 1e-300)) return std::nullopt;
  const Point3 w = Point3(r) / r.w;
  if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z)) return std::nullopt;
  return w;
}

double pointSegment(const Point3& p, const Point3& a, const Point3& b) {
  const Vector3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

/// The part [t0, t1] of segment a→b inside every half-space; false if none.
bool clipSegment(std::span<const HalfSpace3> volume, const Point3& a, const Point3& b, double& t0, double& t1) {
  t0 = 0;
  t1 = 1;
  for (const HalfSpace3& h : volume) {
    const double da = side(h, a), db = side(h, b);
    if (da < 0 && db < 0) return false;
    if (da < 0)
      t0 = std::max(t0, da / (da - db));
    else if (db < 0)
      t1 = std::min(t1, da / (da - db));
  }
  return t0 <= t1;
}

/// A closed contour cut by every half-space (Sutherland–Hodgman: the odd-even region of all the
/// cut contours of an area is the area's part inside).
std::vector<Point3> clipContour(std::span<const HalfSpace3> volume, std::vector<Point3> polygon) {
  std::vector<Point3> next;
  for (const HalfSpace3& h : volume) {
    next.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Point3& a = polygon[i];
      const Point3& b = polygon[(i + 1) % polygon.size()];
      const double da = side(h, a), db = side(h, b);
      if (da >= 0) next.push_back(a);
      if ((da >= 0) != (db >= 0)) next.push_back(a + (da / (da - db)) * (b - a));
    }
    polygon.swap(next);
    if (polygon.empty()) break;
  }
  return polygon;
}

double markers(const Point3& ref, const std::vector<Point3>& world, std::span<const HalfSpace3> volume) {
  double best = infinity;
  for (const Point3& p : world)
    if (inside(volume, p)) best = std::min(best, glm::length(p - ref));
  return best;
}

double polyline(const Point3& ref, const std::vector<Point3>& world, std::span<const HalfSpace3> volume) {
  if (world.size() == 1) return markers(ref, world, volume);
  double best = infinity;
  for (std::size_t i = 0; i + 1 < world.size(); ++i) {
    double t0 = 0, t1 = 1;
    const Point3 &a = world[i], &b = world[i + 1];
    if (!clipSegment(volume, a, b, t0, t1)) continue;
    best = std::min(best, pointSegment(ref, a + t0 * (b - a), a + t1 * (b - a)));
  }
  return best;
}

/// The nearest point of an area: in its plane, inside by the odd-even rule → the distance to
/// the plane; else the nearest boundary point.
double area(const Point3& ref, std::vector<std::vector<Point3>> contours, std::span<const HalfSpace3> volume) {
  for (auto& c : contours) c = clipContour(volume, std::move(c));
  std::erase_if(contours, [](const std::vector<Point3>& c) { return c.size() < 2; });
  if (contours.empty()) return infinity;
  double edges = infinity;
  Vector3 normal(0.0);  // Newell's
  for (const auto& c : contours)
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Point3 &a = c[i], &b = c[(i + 1) % c.size()];
      edges = std::min(edges, pointSegment(ref, a, b));
      normal += Vector3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
  const double length = glm::length(normal);
  if (!(length > 0)) return edges;  // no plane: a degenerate area is its boundary
  normal /= length;
  const double height = glm::dot(ref - contours.front().front(), normal);
  const Point3 foot = ref - height * normal;
  // Odd-even in the plane, projected along the normal's major axis.
  const int drop = std::abs(normal.x) >= std::abs(normal.y) && std::abs(normal.x) >= std::abs(normal.z) ? 0
                   : std::abs(normal.y) >= std::abs(normal.z)                                           ? 1
                                                                                                        : 2;
  const int u = drop == 0 ? 1 : 0, v = drop == 2 ? 1 : 2;
  bool in = false;
  for (const auto& c : contours)
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
      const Point3 &a = c[i], &b = c[j];
      if ((a[v] > foot[v]) != (b[v] > foot[v]) && foot[u] < (b[u] - a[u]) * (foot[v] - a[v]) / (b[v] - a[v]) + a[u])
        in = !in;
    }
  return in ? std::abs(height) : edges;
}

template <class P>
std::vector<Point3> lifted(const std::vector<P>& points) {
  std::vector<Point3> out;
  for (const P& p : points) {
    if constexpr (std::is_same_v<P, Point3>)
      out.push_back(p);
    else
      out.emplace_back(p.x, p.y, 0.0);
  }
  return out;
}

class Searcher final : public TraversalObserver {
 public:
  explicit Searcher(const SpatialSearch& s) : s_(s) {}
  TraversalEvents wantedEvents() const override { return TraversalEvents::Primitives; }
  void primitive(const TraversalContext& at, const Element& e, const TraversalState& state) override {
    if (!afterStartWithinCeiling(at.path)) return;
    for (const Filter& f : s_.normal)
      if (!f.eligible(state.nameSet)) return;
    for (const Filter& f : s_.inverted)
      if (f.eligible(state.nameSet)) return;
    const bool clip =
        s_.modellingClipping == ClippingIndicator::Clip && state.modellingClippingIndicator == ClippingIndicator::Clip;
    const std::span<const HalfSpace3> volume = clip ? state.modellingClippingVolume() : std::span<const HalfSpace3>{};
    const Matrix4& c = state.composite();
    const auto world = [&](const std::vector<Point3>& points, std::vector<Point3>& out) {
      for (const Point3& p : points) {
        const auto w = toWorld(c, p);
        if (!w) return false;
        out.push_back(*w);
      }
      return true;
    };
    double d = infinity;
    std::vector<Point3> w;
    visitPrimitive(e, [&](const auto& p) {
      using T = std::decay_t<decltype(p)>;
      if constexpr (std::is_same_v<T, Polymarker3> || std::is_same_v<T, Polymarker>) {
        if (world(lifted(p.points), w)) d = markers(s_.reference, w, volume);
      } else if constexpr (std::is_same_v<T, Polyline3> || std::is_same_v<T, Polyline>) {
        if (world(lifted(p.points), w)) d = polyline(s_.reference, w, volume);
      } else if constexpr (std::is_same_v<T, FillArea3> || std::is_same_v<T, FillArea>) {
        if (world(lifted(p.points), w)) d = area(s_.reference, {w}, volume);
      } else if constexpr (std::is_same_v<T, FillAreaSet3> || std::is_same_v<T, FillAreaSet>) {
        std::vector<std::vector<Point3>> sets;
        for (const auto& set : p.sets) {
          std::vector<Point3>& out = sets.emplace_back();
          if (!world(lifted(set), out)) return;
        }
        d = area(s_.reference, std::move(sets), volume);
      } else if constexpr (std::is_same_v<T, CellArray3> || std::is_same_v<T, CellArray>) {
        // The parallelogram P, Q, Q + R − P, R the cells cover, as an area; an empty array
        // covers nothing.
        if (p.colours.dx <= 0 || p.colours.dy <= 0) return;
        const CellParallelogram g = cellParallelogram(p);
        if (world({g.p, g.q, g.q + g.r - g.p, g.r}, w)) d = area(s_.reference, {w}, volume);
      } else if constexpr (std::is_same_v<T, GeneralizedDrawingPrimitive3> ||
                           std::is_same_v<T, GeneralizedDrawingPrimitive>) {
        // The drawn shape (within 1/1000 of its size): an area or an arc; nothing for a GDP
        // no workstation draws.
        const std::optional<GdpConic> g = gdpConic(p);
        if (!g || !world(gdpOutline(*g), w)) return;
        d = g->area ? area(s_.reference, {w}, volume) : polyline(s_.reference, w, volume);
      } else if constexpr (std::is_same_v<T, Text3> || std::is_same_v<T, Text>) {
        if (world(lifted(std::vector{p.position}), w)) d = markers(s_.reference, w, volume);
      } else if constexpr (std::is_same_v<T, AnnotationText3> || std::is_same_v<T, AnnotationText>) {
        if (world(lifted(std::vector{p.referencePoint}), w)) d = markers(s_.reference, w, volume);
      } else {
        static_assert(alwaysFalse<T>, "every output primitive has a search distance");
      }
    });
    if (!(d <= s_.distance)) return;
    for (const PathLevel& level : at.path) found_.push_back({level.structure, level.element});
    stopTraversal();
  }
  Path take() { return std::move(found_); }

 private:
  /// In traversal order after the start path's element (not inside it), and inside the
  /// instance of the ceiling's structure the start path goes through.
  bool afterStartWithinCeiling(std::span<const PathLevel> path) const {
    const Path& start = s_.startPath;
    const auto ceiling = static_cast<std::size_t>(s_.ceiling);
    if (path.size() < ceiling) return false;
    for (std::size_t i = 0; i + 1 < ceiling; ++i)
      if (path[i].element != start[i].element) return false;
    for (std::size_t i = 0; i < std::min(path.size(), start.size()); ++i)
      if (path[i].element != start[i].element) return path[i].element > start[i].element;
    return false;  // the start element itself, or inside it
  }
  const SpatialSearch& s_;
  Path found_;
};

ErrorCode checkStartPath(const StructureStore& store, const SpatialSearch& s) {
  if (s.startPath.empty()) return ErrorCode::StartPathNotFound;
  for (std::size_t i = 0; i < s.startPath.size(); ++i) {
    const Structure* structure = store.find(s.startPath[i].structure);
    const int e = s.startPath[i].element;
    if (!structure || e < 0 || static_cast<std::size_t>(e) > structure->size()) return ErrorCode::StartPathNotFound;
    if (i + 1 < s.startPath.size()) {
      const StructureId* child =
          e > 0 ? executedStructure(structure->elements()[static_cast<std::size_t>(e) - 1]) : nullptr;
      if (!child || *child != s.startPath[i + 1].structure) return ErrorCode::StartPathNotFound;
    }
  }
  if (s.ceiling < 1 || static_cast<std::size_t>(s.ceiling) > s.startPath.size())
    return ErrorCode::SearchCeilingOutOfRange;
  return ErrorCode::None;
}

}  // namespace

Inquiry<Path> incrementalSpatialSearch3(const StructureStore& store, const SpatialSearch& search) {
  if (const ErrorCode e = checkStartPath(store, search); e != ErrorCode::None) return {e, {}};
  Searcher searcher(search);
  Traverser(store).traverse(search.startPath.front().structure, searcher);
  return {ErrorCode::None, searcher.take()};
}

Inquiry<Path> incrementalSpatialSearch(const StructureStore& store, const Point2& reference, SpatialSearch search) {
  search.reference = Point3(reference, 0.0);
  return incrementalSpatialSearch3(store, search);
}

}  // namespace phigs
