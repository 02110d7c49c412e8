#include <phigs/geometry/tessellation.hpp>

#include <GL/glu.h>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <cmath>
#include <cstdint>
#include <memory>

namespace phigs::geometry {

namespace {

/// Vertex "data" handed through GLU: the vertex number plus one, carried in the pointer. Plus
/// one because GLU marks a combine's unused sources with null, which vertex 0 would be too.
void* asData(std::size_t index) { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(index + 1)); }
std::int32_t fromData(void* data) { return static_cast<std::int32_t>(reinterpret_cast<std::uintptr_t>(data) - 1); }

struct Sink {
  Tessellation* out = nullptr;
  bool failed = false;
};

void GLAPIENTRY onVertex(void* vertex, void* sink) {
  static_cast<Sink*>(sink)->out->triangles.push_back(fromData(vertex));
}
void GLAPIENTRY onCombine(GLdouble coords[3], void* vertices[4], GLfloat weights[4], void** result, void* sink) {
  Tessellation& t = *static_cast<Sink*>(sink)->out;
  AddedVertex a;
  for (std::size_t k = 0; k < 4; ++k) {
    // GLU passes null for the unused sources of a two-edge crossing.
    a.from[k] = vertices[k] ? fromData(vertices[k]) : 0;
    a.weight[k] = vertices[k] ? static_cast<double>(weights[k]) : 0.0;
  }
  *result = asData(t.points.size());
  t.points.emplace_back(coords[0], coords[1]);
  t.added.push_back(a);
}
// With an edge-flag callback GLU emits independent triangles only (no fans or strips).
void GLAPIENTRY onEdgeFlag(GLboolean, void*) {}
void GLAPIENTRY onError(GLenum, void* sink) { static_cast<Sink*>(sink)->failed = true; }

using Callback = void(GLAPIENTRY*)();

/// GLU sweeps along x. Crossings on an edge parallel to the sweep line (a pentagram turned by
/// 90°: two of its crossings lie on its vertical edge) are found or lost by the last bit of
/// rounding; of 20 000 pentagrams at multiples of 15°, 18° and 90°, 858 lost crossings, and
/// filled the wrong region. Axis-parallel edges being the common ones, the contours are handed
/// to GLU turned by this angle (radians) about their first vertex (then none of the 20 000
/// failed; the translation alone brought it to 109).
constexpr double sweepTurn = 0.3;

bool usable(const std::vector<Point2>& contour) {
  if (contour.size() < 3) return false;
  for (const Point2& p : contour)  // GLU refuses coordinates beyond GLU_TESS_MAX_COORD
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > 1e150 || std::abs(p.y) > 1e150) return false;
  return true;
}

}  // namespace

Tessellation tessellate(const std::vector<std::vector<Point2>>& contours, WindingRule rule) {
  Tessellation t;
  for (const auto& c : contours) t.points.insert(t.points.end(), c.begin(), c.end());
  t.inputVertices = t.points.size();
  // Coordinates GLU reads: they must stay where they are until the polygon ends. They are
  // turned by sweepTurn (see there) about the first vertex.
  std::vector<std::array<GLdouble, 3>> coords(t.points.size());
  const Point2 pivot = t.points.empty() ? Point2(0.0) : t.points[0];
  const double cosTurn = std::cos(sweepTurn), sinTurn = std::sin(sweepTurn);
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const Point2 d = t.points[i] - pivot;
    coords[i] = {cosTurn * d.x - sinTurn * d.y, sinTurn * d.x + cosTurn * d.y, 0.0};
  }

  const std::unique_ptr<GLUtesselator, void (*)(GLUtesselator*)> tess(gluNewTess(), gluDeleteTess);
  if (!tess) return t;
  Sink sink{&t};
  gluTessProperty(tess.get(), GLU_TESS_WINDING_RULE,
                  rule == WindingRule::OddEven ? GLU_TESS_WINDING_ODD : GLU_TESS_WINDING_NONZERO);
  gluTessNormal(tess.get(), 0, 0, 1);  // the plane is known: GLU need not guess it
  gluTessCallback(tess.get(), GLU_TESS_VERTEX_DATA, reinterpret_cast<Callback>(&onVertex));
  gluTessCallback(tess.get(), GLU_TESS_COMBINE_DATA, reinterpret_cast<Callback>(&onCombine));
  gluTessCallback(tess.get(), GLU_TESS_EDGE_FLAG_DATA, reinterpret_cast<Callback>(&onEdgeFlag));
  gluTessCallback(tess.get(), GLU_TESS_ERROR_DATA, reinterpret_cast<Callback>(&onError));
  gluTessBeginPolygon(tess.get(), &sink);
  std::size_t base = 0;
  for (const auto& c : contours) {
    if (usable(c)) {
      gluTessBeginContour(tess.get());
      for (std::size_t i = 0; i < c.size(); ++i) gluTessVertex(tess.get(), coords[base + i].data(), asData(base + i));
      gluTessEndContour(tess.get());
    }
    base += c.size();
  }
  gluTessEndPolygon(tess.get());
  for (std::size_t i = t.inputVertices; i < t.points.size(); ++i) {  // GLU's coordinates, turned back
    const Point2 q = t.points[i];
    t.points[i] = pivot + Point2(cosTurn * q.x + sinTurn * q.y, -sinTurn * q.x + cosTurn * q.y);
  }
  if (sink.failed || t.triangles.size() % 3 != 0) {
    t.triangles.clear();
    return t;
  }
  // Turned, collinear input is collinear only to rounding: GLU returns slivers of it, which
  // the input as given has not. Triangles below 1e-12 of the extent squared are dropped.
  Point2 lo(0.0), hi(0.0);
  for (std::size_t i = 0; i < t.triangles.size(); ++i) {  // over the vertices GLU used
    const Point2 p = t.points[static_cast<std::size_t>(t.triangles[i])];
    lo = i == 0 ? p : glm::min(lo, p);
    hi = i == 0 ? p : glm::max(hi, p);
  }
  const double tiny = 1e-12 * glm::dot(hi - lo, hi - lo);
  std::size_t kept = 0;
  for (std::size_t i = 0; i + 2 < t.triangles.size(); i += 3) {
    const Point2 a = t.points[static_cast<std::size_t>(t.triangles[i])];
    const Point2 b = t.points[static_cast<std::size_t>(t.triangles[i + 1])];
    const Point2 d = t.points[static_cast<std::size_t>(t.triangles[i + 2])];
    if (std::abs((b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y)) <= tiny) continue;
    for (std::size_t k = 0; k < 3; ++k) t.triangles[kept++] = t.triangles[i + k];
  }
  t.triangles.resize(kept);
  return t;
}

}  // namespace phigs::geometry
