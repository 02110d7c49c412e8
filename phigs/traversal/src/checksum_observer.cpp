#include <phigs/checksum_observer.hpp>

#include <glm/vec4.hpp>

#include <type_traits>

namespace phigs {

void ChecksumObserver::primitive(const TraversalContext&, const Element& e, const TraversalState& state) {
  const Matrix4& c = state.composite();
  ++sums_.instances;
  sums_.composite += c[3][0] + c[3][1] + c[3][2];  // GLM is column-major: C[r][3] = c[3][r]
  if (transformPoints_) addWorldPoints(c, e);
}

void ChecksumObserver::addWorldPoints(const Matrix4& c, const Element& e) {
  // Added point by point: the same sums in the same order as the baseline's
  // `points += x + y + z`, so the checksums agree bit for bit.
  auto add = [&c, this](const glm::dvec4& p) {
    const glm::dvec4 w = c * p;
    sums_.points += w.x + w.y + w.z;
  };
  std::visit(
      [&](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, Polyline3> || std::is_same_v<T, Polymarker3> || std::is_same_v<T, FillArea3>) {
          for (const Point3& q : p.points) add(glm::dvec4(q, 1.0));
        } else if constexpr (std::is_same_v<T, Polyline> || std::is_same_v<T, Polymarker> ||
                             std::is_same_v<T, FillArea>) {
          for (const Point2& q : p.points) add(glm::dvec4(q, 0.0, 1.0));
        } else if constexpr (std::is_same_v<T, FillAreaSet3>) {
          for (const auto& set : p.sets)
            for (const Point3& q : set) add(glm::dvec4(q, 1.0));
        } else if constexpr (std::is_same_v<T, FillAreaSet>) {
          for (const auto& set : p.sets)
            for (const Point2& q : set) add(glm::dvec4(q, 0.0, 1.0));
        }
      },
      e);
}

}  // namespace phigs
