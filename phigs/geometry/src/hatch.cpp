#include <phigs/geometry/hatch.hpp>

#include <algorithm>
#include <cmath>

namespace phigs::geometry {

std::vector<Segment2> hatchSegments(const std::vector<std::vector<Point2>>& contours, const HatchLines& family,
                                    const Box2& window) {
  std::vector<Segment2> out;
  if (!(family.spacing > 0) || !std::isfinite(family.spacing) || !std::isfinite(family.angle)) return out;
  // The hatch frame: lines of the family are the lines v = k · spacing.
  const double c = std::cos(family.angle), s = std::sin(family.angle);
  const auto toFrame = [&](const Point2& p) { return Point2(c * p.x + s * p.y, -s * p.x + c * p.y); };
  const auto fromFrame = [&](double u, double v) { return Point2(c * u - s * v, s * u + c * v); };

  std::vector<std::vector<Point2>> framed;
  framed.reserve(contours.size());
  double vmin = INFINITY, vmax = -INFINITY;
  for (const auto& contour : contours) {
    if (contour.size() < 2) continue;
    auto& f = framed.emplace_back();
    f.reserve(contour.size());
    for (const Point2& p : contour) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return {};
      f.push_back(toFrame(p));
      vmin = std::min(vmin, f.back().y);
      vmax = std::max(vmax, f.back().y);
    }
  }
  if (framed.empty()) return out;
  // Only lines that meet the window: its corners' extent across the family.
  double wmin = INFINITY, wmax = -INFINITY;
  for (const Point2& corner :
       {window.min, Point2(window.max.x, window.min.y), window.max, Point2(window.min.x, window.max.y)}) {
    const double v = toFrame(corner).y;
    wmin = std::min(wmin, v);
    wmax = std::max(wmax, v);
  }
  vmin = std::max(vmin, wmin);
  vmax = std::min(vmax, wmax);
  if (!(vmin <= vmax)) return out;
  const double first = std::ceil(vmin / family.spacing), last = std::floor(vmax / family.spacing);
  // Beyond 2^52 a line number no longer counts by one; more lines than that cap is no hatch.
  if (!(std::abs(first) < 0x1p52 && std::abs(last) < 0x1p52 && last - first < maxHatchFamilyLines)) return out;
  std::vector<double> crossings;
  for (double k = first; k <= last; ++k) {
    const double v = k * family.spacing;
    crossings.clear();
    for (const auto& f : framed)
      for (std::size_t i = 0, j = f.size() - 1; i < f.size(); j = i++) {
        const Point2& a = f[j];
        const Point2& b = f[i];
        if ((a.y <= v) != (b.y <= v)) crossings.push_back(a.x + (v - a.y) * (b.x - a.x) / (b.y - a.y));
      }
    std::sort(crossings.begin(), crossings.end());
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2)
      if (crossings[i + 1] > crossings[i]) out.push_back({fromFrame(crossings[i], v), fromFrame(crossings[i + 1], v)});
  }
  return out;
}

double gridCellsCovered(const std::array<Point2, 3>& t) {
  double cells = 1;
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = std::min({t[0][axis], t[1][axis], t[2][axis]});
    const double hi = std::max({t[0][axis], t[1][axis], t[2][axis]});
    // Out there cells are no longer counted by one (and their numbers overflow an int64).
    if (!(std::abs(lo) <= maxGridCoordinate && std::abs(hi) <= maxGridCoordinate)) return INFINITY;
    cells *= std::floor(hi) - std::floor(lo) + 1;
  }
  return cells;
}

namespace {

/// Keeps the part of `in` where sign · (p[axis] − bound) ≥ 0.
void clipAgainst(const std::vector<Point2>& in, int axis, double bound, double sign, std::vector<Point2>& out) {
  out.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Point2& a = in[i];
    const Point2& b = in[(i + 1) % in.size()];
    const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) {
      const double t = da / (da - db);
      Point2 q = a + t * (b - a);
      q[axis] = bound;  // exactly on the cell edge, so neighbouring pieces share it
      out.push_back(q);
    }
  }
}

double twiceArea(const std::vector<Point2>& p) {
  double a = 0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += p[j].x * p[i].y - p[i].x * p[j].y;
  return a;
}

}  // namespace

void clipTriangleToGrid(const std::array<Point2, 3>& t, std::vector<GridPiece>& out) {
  if (!std::isfinite(gridCellsCovered(t))) return;
  const double x0 = std::floor(std::min({t[0].x, t[1].x, t[2].x})), x1 = std::floor(std::max({t[0].x, t[1].x, t[2].x}));
  const double y0 = std::floor(std::min({t[0].y, t[1].y, t[2].y})), y1 = std::floor(std::max({t[0].y, t[1].y, t[2].y}));
  const double whole = std::abs(twiceArea({t.begin(), t.end()}));
  if (!(whole > 0)) return;
  std::vector<Point2> column, a, b;
  const std::vector<Point2> triangle(t.begin(), t.end());
  for (double x = x0; x <= x1; ++x) {
    // The triangle's strip x ≤ p.x ≤ x + 1 first, then each cell of the strip.
    clipAgainst(triangle, 0, x, 1, a);
    clipAgainst(a, 0, x + 1, -1, column);
    if (column.size() < 3) continue;
    for (double y = y0; y <= y1; ++y) {
      clipAgainst(column, 1, y, 1, a);
      clipAgainst(a, 1, y + 1, -1, b);
      if (b.size() < 3 || std::abs(twiceArea(b)) <= 1e-12 * whole) continue;
      out.push_back({static_cast<std::int64_t>(x), static_cast<std::int64_t>(y), b});
    }
  }
}

}  // namespace phigs::geometry
