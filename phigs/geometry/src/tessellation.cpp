#include <phigs/geometry/tessellation.hpp>

#include <GL/glu.h>

#include <cmath>
#include <cstdint>
#include <memory>

namespace phigs::geometry {

namespace {

/// Vertex "data" handed through GLU: the vertex number itself, carried in the pointer.
void* asData(std::size_t index) { return reinterpret_cast<void*>(static_cast<std::uintptr_t>(index)); }
std::int32_t fromData(void* data) { return static_cast<std::int32_t>(reinterpret_cast<std::uintptr_t>(data)); }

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

bool usable(const std::vector<Point2>& contour) {
  if (contour.size() < 3) return false;
  for (const Point2& p : contour)  // GLU refuses coordinates beyond GLU_TESS_MAX_COORD
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > 1e150 || std::abs(p.y) > 1e150)
      return false;
  return true;
}

} // namespace

Tessellation tessellate(const std::vector<std::vector<Point2>>& contours, WindingRule rule) {
  Tessellation t;
  for (const auto& c : contours) t.points.insert(t.points.end(), c.begin(), c.end());
  t.inputVertices = t.points.size();
  // Coordinates GLU reads: they must stay where they are until the polygon ends.
  std::vector<std::array<GLdouble, 3>> coords(t.points.size());
  for (std::size_t i = 0; i < t.points.size(); ++i) coords[i] = {t.points[i].x, t.points[i].y, 0.0};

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
  if (sink.failed || t.triangles.size() % 3 != 0) t.triangles.clear();
  return t;
}

} // namespace phigs::geometry
