#include <phigs/half_space.hpp>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace phigs {

HalfSpace3 transformHalfSpace(const HalfSpace3& h, const Matrix4& m) noexcept {
  const glm::dvec4 p = m * glm::dvec4(h.point, 1.0);
  const Point3 point = p.w != 0.0 && p.w != 1.0 ? Point3(p) / p.w : Point3(p);
  const glm::dmat3 linear(m);
  const double det = glm::determinant(linear);
  // The cofactor matrix is det · (inverse transpose) and exists for a singular m too; only the
  // determinant's sign matters for the side (a mirror has det < 0).
  glm::dmat3 cofactor;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) {
      const int c1 = (c + 1) % 3, c2 = (c + 2) % 3, r1 = (r + 1) % 3, r2 = (r + 2) % 3;
      cofactor[c][r] = linear[c1][r1] * linear[c2][r2] - linear[c2][r1] * linear[c1][r2];
    }
  Vector3 normal = cofactor * h.normal;
  if (det < 0.0) normal = -normal;
  return {point, normal};
}

}  // namespace phigs
