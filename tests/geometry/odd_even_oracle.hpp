#pragma once
// The definitions the fill tests compare against (shared by tests/geometry and tests/vtk).
#include <phigs/matrix.hpp>

#include <cmath>
#include <vector>

namespace phigs::testing {

/// PHIGS's fill rule, by its definition: a ray from p crosses the contours an odd number of times.
inline bool insideOddEven(const std::vector<std::vector<Point2>>& contours, Point2 p) {
  bool in = false;
  for (const auto& c : contours)
    for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++)
      if ((c[i].y > p.y) != (c[j].y > p.y) && p.x < (c[j].x - c[i].x) * (p.y - c[i].y) / (c[j].y - c[i].y) + c[i].x)
        in = !in;
  return in;
}

/// A five-pointed star drawn in one stroke (each vertex joined to the next but one), centred at
/// (cx, cy), its first point straight up: self-intersecting, its centre pentagon outside by
/// the odd-even rule.
inline std::vector<Point2> pentagram(double cx, double cy, double radius) {
  std::vector<Point2> out;
  for (int k = 0; k < 5; ++k) {
    const double a = 1.5707963267948966 + k * 2.5132741228718345;  // 90° + k · 144°
    out.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a));
  }
  return out;
}

}  // namespace phigs::testing
