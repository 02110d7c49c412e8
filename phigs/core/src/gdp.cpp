#include <phigs/gdp.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace phigs {

namespace {
constexpr std::array curveSets{GdpAttributeSet::Polyline};
constexpr std::array areaSets{GdpAttributeSet::Interior, GdpAttributeSet::Edge};
constexpr double twoPi = 2 * std::numbers::pi;

// The data records: circle (radius), arc (radius, start, end), arc close (radius, start, end,
// closure); ellipse (), elliptical arc (start, end), elliptical arc close (start, end, closure).
// Circles take their centre, ellipses their centre and the ends of two conjugate semi-axes.
constexpr std::array<RegisteredGdp, 6> registered{{
    {-2, "circle", 1, 1, true},
    {-3, "circular arc", 1, 3, false},
    {-4, "circular arc close", 1, 4, true},
    {-8, "ellipse", 3, 0, true},
    {-9, "elliptical arc", 3, 2, false},
    {-10, "elliptical arc close", 3, 3, true},
}};

/// The sweep from `start` to `end` counter-clockwise, in (0, 2π]: equal angles are a full turn.
double sweepOf(double start, double end) {
  double s = std::fmod(end - start, twoPi);
  if (s <= 0) s += twoPi;
  return s;
}

std::optional<GdpConic> conic(int identifier, const std::vector<double>& d, const std::vector<Point3>& p) {
  const RegisteredGdp* g = registeredGdp(identifier);
  if (!g || p.size() != g->points || d.size() != g->data) return std::nullopt;
  GdpConic c;
  c.centre = p[0];
  c.area = g->area;
  c.sweep = twoPi;
  std::size_t angles = 0;  // where the start and end angles are in the data record
  if (g->points == 1) {
    if (!(d[0] > 0)) return std::nullopt;
    c.u = Vector3(d[0], 0, 0);
    c.v = Vector3(0, d[0], 0);
    angles = 1;
  } else {
    c.u = p[1] - p[0];
    c.v = p[2] - p[0];
    if (!(glm::length(glm::cross(c.u, c.v)) > 0)) return std::nullopt;  // no plane
  }
  if (d.size() >= angles + 2) {
    c.start = d[angles];
    c.sweep = sweepOf(d[angles], d[angles + 1]);
    if (d.size() == angles + 3) {
      const double k = d[angles + 2];
      if (k != 0 && k != 1) return std::nullopt;
      c.closure = k == 0 ? GdpClosure::Pie : GdpClosure::Chord;
    }
  }
  return c;
}

std::vector<Point3> lift(const std::vector<Point2>& points) {
  std::vector<Point3> out;
  out.reserve(points.size());
  for (const Point2& q : points) out.emplace_back(q, 0.0);
  return out;
}
}  // namespace

std::span<const GdpAttributeSet> RegisteredGdp::attributeSets() const noexcept {
  if (area) return areaSets;
  return curveSets;
}

std::span<const RegisteredGdp> registeredGdps() noexcept { return registered; }

std::span<const RegisteredGse> registeredGses() noexcept { return {}; }

const RegisteredGdp* registeredGdp(int identifier) noexcept {
  const auto* it = std::find_if(registered.begin(), registered.end(),
                                [&](const RegisteredGdp& g) { return g.identifier == identifier; });
  return it == registered.end() ? nullptr : &*it;
}

bool GdpConic::fullTurn() const noexcept { return sweep >= twoPi; }

std::optional<GdpConic> gdpConic(const GeneralizedDrawingPrimitive3& e) {
  return conic(e.identifier, e.data, e.points);
}
std::optional<GdpConic> gdpConic(const GeneralizedDrawingPrimitive& e) {
  return conic(e.identifier, e.data, lift(e.points));
}

int gdpSegments(const GdpConic& c, double radius, double tolerance) noexcept {
  const int least = c.fullTurn() ? 4 : 1;
  if (!(radius > tolerance) || !(tolerance > 0)) return least;
  // A chord over the angle a deviates from the circle of radius r by r·(1 − cos(a/2)); an affine
  // image of the circle (an ellipse, a circle under a scale) by at most its largest semi-axis times that.
  const double step = 2 * std::acos(1 - tolerance / radius);
  const double n = std::ceil(c.sweep / step);
  return static_cast<int>(std::clamp(n, static_cast<double>(least), 4096.0));
}

std::vector<Point3> gdpOutline(const GdpConic& c, int segments) {
  std::vector<Point3> out;
  const bool full = c.fullTurn();
  const int n = std::max(segments, 1);
  out.reserve(static_cast<std::size_t>(n) + 2);
  const int last = full ? n - 1 : n;
  for (int i = 0; i <= last; ++i) {
    const double t = c.start + c.sweep * i / n;
    out.push_back(c.centre + std::cos(t) * c.u + std::sin(t) * c.v);
  }
  if (c.area && !full && c.closure == GdpClosure::Pie) out.push_back(c.centre);
  return out;
}

std::vector<Point3> gdpOutline(const GdpConic& c) {
  const double radius = std::max(glm::length(c.u), glm::length(c.v));
  return gdpOutline(c, gdpSegments(c, radius, radius * 1e-3));
}

}  // namespace phigs
