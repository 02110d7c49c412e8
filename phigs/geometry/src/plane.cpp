#include <phigs/geometry/plane.hpp>

#include <glm/geometric.hpp>

namespace phigs::geometry {

Vector3 areaNormal(const std::vector<std::vector<Point3>>& sets) {
  Vector3 newell(0.0);
  const Point3* first = nullptr;
  for (const auto& s : sets)
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Point3& a = s[i];
      const Point3& b = s[(i + 1) % s.size()];
      newell += Vector3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
      if (!first) first = &a;
    }
  if (!first) return newell;
  Point3 far = *first;
  for (const auto& s : sets)
    for (const Point3& p : s)
      if (glm::length(p - *first) > glm::length(far - *first)) far = p;
  const Vector3 axis = far - *first;
  Vector3 best(0.0);
  for (const auto& s : sets)
    for (const Point3& p : s) {
      const Vector3 c = glm::cross(axis, p - *first);
      if (glm::length(c) > glm::length(best)) best = c;
    }
  // |newell| is twice the net area; compare it with the spread of the points.
  return glm::length(newell) > 1e-9 * glm::length(best) ? newell : best;
}

}  // namespace phigs::geometry
