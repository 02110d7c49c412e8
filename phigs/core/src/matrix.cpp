#include <phigs/matrix.hpp>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <cmath>
#include <glm/geometric.hpp>

namespace phigs {

Matrix4 fromRowMajor(const RowMajor4& v) noexcept {
  Matrix4 m(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = v[static_cast<std::size_t>(r * 4 + c)];
  return m;
}

Matrix3 fromRowMajor(const RowMajor3& v) noexcept {
  Matrix3 m(1.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = v[static_cast<std::size_t>(r * 3 + c)];
  return m;
}

RowMajor4 toRowMajor(const Matrix4& m) noexcept {
  RowMajor4 v{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) v[static_cast<std::size_t>(r * 4 + c)] = m[c][r];
  return v;
}

RowMajor3 toRowMajor(const Matrix3& m) noexcept {
  RowMajor3 v{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v[static_cast<std::size_t>(r * 3 + c)] = m[c][r];
  return v;
}

bool isFinite(const Matrix4& m) noexcept {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

bool isFinite(const Matrix3& m) noexcept {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

namespace {

void multiplyPortable(Matrix4& out, const Matrix4& a, const Matrix4& b) noexcept { out = a * b; }

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
/// Column i of a·b is Σ_k a[k]·b[i][k], summed k = 0..3 left to right as GLM does; mul and add
/// stay separate instructions (the "avx" target has no FMA), so the rounding is GLM's.
__attribute__((target("avx"))) void multiplyAvx(Matrix4& out, const Matrix4& a, const Matrix4& b) noexcept {
  const double* pa = &a[0][0];
  const double* pb = &b[0][0];
  double* po = &out[0][0];
  // All of a is in registers before anything is stored, and column i of the product needs only
  // column i of b: so each column is stored as soon as it is made, even when out is a or b.
  const __m256d a0 = _mm256_loadu_pd(pa), a1 = _mm256_loadu_pd(pa + 4), a2 = _mm256_loadu_pd(pa + 8),
                a3 = _mm256_loadu_pd(pa + 12);
  for (int i = 0; i < 4; ++i) {
    const double* column = pb + 4 * i;
    __m256d sum = _mm256_mul_pd(a0, _mm256_broadcast_sd(column));
    sum = _mm256_add_pd(sum, _mm256_mul_pd(a1, _mm256_broadcast_sd(column + 1)));
    sum = _mm256_add_pd(sum, _mm256_mul_pd(a2, _mm256_broadcast_sd(column + 2)));
    _mm256_storeu_pd(po + 4 * i, _mm256_add_pd(sum, _mm256_mul_pd(a3, _mm256_broadcast_sd(column + 3))));
  }
}
#endif

MultiplyFunction selectMultiply() noexcept {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (__builtin_cpu_supports("avx")) return multiplyAvx;
#endif
  return multiplyPortable;
}

}  // namespace

MultiplyFunction multiplyFunction() noexcept {
  static const MultiplyFunction implementation = selectMultiply();
  return implementation;
}

void multiply(Matrix4& out, const Matrix4& a, const Matrix4& b) noexcept { multiplyFunction()(out, a, b); }

Matrix4 expand2D(const Matrix3& m) noexcept {
  // Row/column indices 0,1 keep their place; 2D index 2 (homogeneous) becomes 3D index 3.
  constexpr int map[3] = {0, 1, 3};
  Matrix4 e(1.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e[map[c]][map[r]] = m[c][r];
  return e;
}

Matrix4 translate3(const Vector3& t) noexcept {
  Matrix4 m(1.0);
  m[3][0] = t.x;
  m[3][1] = t.y;
  m[3][2] = t.z;
  return m;
}

Matrix4 scale3(const Vector3& s) noexcept {
  Matrix4 m(1.0);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  return m;
}

Matrix4 rotateX(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Matrix4 m(1.0);
  entry(m, 1, 1) = c;
  entry(m, 1, 2) = -s;
  entry(m, 2, 1) = s;
  entry(m, 2, 2) = c;
  return m;
}

Matrix4 rotateY(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Matrix4 m(1.0);
  entry(m, 0, 0) = c;
  entry(m, 0, 2) = s;
  entry(m, 2, 0) = -s;
  entry(m, 2, 2) = c;
  return m;
}

Matrix4 rotateZ(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Matrix4 m(1.0);
  entry(m, 0, 0) = c;
  entry(m, 0, 1) = -s;
  entry(m, 1, 0) = s;
  entry(m, 1, 1) = c;
  return m;
}

Matrix4 composeMatrix3(const Matrix4& a, const Matrix4& b) noexcept { return a * b; }

Matrix4 buildTransformationMatrix3(const Point3& fp, const Vector3& shift, double ax, double ay, double az,
                                   const Vector3& s) noexcept {
  return translate3(shift) * translate3(fp) * rotateZ(az) * rotateY(ay) * rotateX(ax) * scale3(s) * translate3(-fp);
}

Matrix4 composeTransformationMatrix3(const Matrix4& m, const Point3& fp, const Vector3& shift, double ax, double ay,
                                     double az, const Vector3& s) noexcept {
  return buildTransformationMatrix3(fp, shift, ax, ay, az, s) * m;
}

Matrix3 translate(const Vector2& t) noexcept {
  Matrix3 m(1.0);
  m[2][0] = t.x;
  m[2][1] = t.y;
  return m;
}

Matrix3 scale(const Vector2& s) noexcept {
  Matrix3 m(1.0);
  m[0][0] = s.x;
  m[1][1] = s.y;
  return m;
}

Matrix3 rotate(double a) noexcept {
  const double c = std::cos(a), s = std::sin(a);
  Matrix3 m(1.0);
  m[0][0] = c;   // row 0, col 0
  m[1][0] = -s;  // row 0, col 1
  m[0][1] = s;   // row 1, col 0
  m[1][1] = c;
  return m;
}

Matrix3 composeMatrix(const Matrix3& a, const Matrix3& b) noexcept { return a * b; }

Matrix3 buildTransformationMatrix(const Point2& fp, const Vector2& shift, double angle, const Vector2& s) noexcept {
  return translate(shift) * translate(fp) * rotate(angle) * scale(s) * translate(-fp);
}

Matrix3 composeTransformationMatrix(const Matrix3& m, const Point2& fp, const Vector2& shift, double angle,
                                    const Vector2& s) noexcept {
  return buildTransformationMatrix(fp, shift, angle, s) * m;
}

Result<Point3> transformPoint3(const Point3& p, const Matrix4& m) noexcept {
  const glm::dvec4 h = m * glm::dvec4(p, 1.0);
  if (h.w == 0.0 || !std::isfinite(h.w)) return {ErrorCode::PointAtInfinity, {}};
  return {ErrorCode::None, Point3(h.x / h.w, h.y / h.w, h.z / h.w)};
}

Result<Point2> transformPoint(const Point2& p, const Matrix3& m) noexcept {
  const glm::dvec3 h = m * glm::dvec3(p, 1.0);
  if (h.z == 0.0 || !std::isfinite(h.z)) return {ErrorCode::PointAtInfinity, {}};
  return {ErrorCode::None, Point2(h.x / h.z, h.y / h.z)};
}

Result<Matrix4> evaluateViewOrientationMatrix3(const Point3& vrp, const Vector3& vpn, const Vector3& vup) noexcept {
  const double vpnLength = glm::length(vpn);
  if (!(vpnLength > 0.0)) return {ErrorCode::ViewPlaneNormalZero, Matrix4(1.0)};
  if (!(glm::length(vup) > 0.0)) return {ErrorCode::ViewUpVectorZero, Matrix4(1.0)};
  const Vector3 cross = glm::cross(vup, vpn);
  const double crossLength = glm::length(cross);
  // Parallel within rounding: the cross product is negligible relative to the inputs.
  if (!(crossLength > 1e-12 * glm::length(vup) * vpnLength)) return {ErrorCode::ViewUpParallelToNormal, Matrix4(1.0)};
  const Vector3 n = vpn / vpnLength;
  const Vector3 u = cross / crossLength;
  const Vector3 v = glm::cross(n, u);
  Matrix4 m(1.0);
  const Vector3 rows[3] = {u, v, n};
  for (int r = 0; r < 3; ++r) {
    entry(m, r, 0) = rows[r].x;
    entry(m, r, 1) = rows[r].y;
    entry(m, r, 2) = rows[r].z;
    entry(m, r, 3) = -glm::dot(rows[r], vrp);
  }
  return {ErrorCode::None, m};
}

Result<Matrix3> evaluateViewOrientationMatrix(const Point2& vrp, const Vector2& vup) noexcept {
  const double length = glm::length(vup);
  if (!(length > 0.0)) return {ErrorCode::ViewUpVectorZero, Matrix3(1.0)};
  const Vector2 v = vup / length;
  const Vector2 u(v.y, -v.x);  // u × v = +n: the view plane normal points at the viewer
  Matrix3 m(1.0);
  const Vector2 rows[2] = {u, v};
  for (int r = 0; r < 2; ++r) {
    entry(m, r, 0) = rows[r].x;
    entry(m, r, 1) = rows[r].y;
    entry(m, r, 2) = -glm::dot(rows[r], vrp);
  }
  return {ErrorCode::None, m};
}

Result<Matrix3> evaluateViewMappingMatrix(const ViewMapping& map) noexcept {
  const Limit2& vp = map.projectionViewport;
  if (!(map.umin < map.umax) || !(map.vmin < map.vmax)) return {ErrorCode::WindowInvalid, Matrix3(1.0)};
  if (!(vp.xmin < vp.xmax) || !(vp.ymin < vp.ymax)) return {ErrorCode::ViewportInvalid, Matrix3(1.0)};
  if (vp.xmin < 0 || vp.xmax > 1 || vp.ymin < 0 || vp.ymax > 1)
    return {ErrorCode::ProjectionViewportOutsideNpc, Matrix3(1.0)};
  const double sx = (vp.xmax - vp.xmin) / (map.umax - map.umin);
  const double sy = (vp.ymax - vp.ymin) / (map.vmax - map.vmin);
  Matrix3 m(1.0);
  entry(m, 0, 0) = sx;
  entry(m, 0, 2) = vp.xmin - sx * map.umin;
  entry(m, 1, 1) = sy;
  entry(m, 1, 2) = vp.ymin - sy * map.vmin;
  return {ErrorCode::None, m};
}

Result<Matrix4> evaluateViewMappingMatrix3(const ViewMapping3& map) noexcept {
  const Limit3& vp = map.projectionViewport;
  if (!(map.umin < map.umax) || !(map.vmin < map.vmax)) return {ErrorCode::WindowInvalid, Matrix4(1.0)};
  if (!(vp.xmin < vp.xmax) || !(vp.ymin < vp.ymax) || !(vp.zmin <= vp.zmax))
    return {ErrorCode::ViewportInvalid, Matrix4(1.0)};
  if (vp.xmin < 0 || vp.xmax > 1 || vp.ymin < 0 || vp.ymax > 1 || vp.zmin < 0 || vp.zmax > 1)
    return {ErrorCode::ProjectionViewportOutsideNpc, Matrix4(1.0)};
  const double B = map.backPlaneDistance, F = map.frontPlaneDistance, vpd = map.viewPlaneDistance;
  const Point3& prp = map.projectionReferencePoint;
  if (F < B) return {ErrorCode::BackPlaneInFrontOfFrontPlane, Matrix4(1.0)};
  if (F == B && vp.zmax != vp.zmin) return {ErrorCode::FrontEqualsBackPlane, Matrix4(1.0)};
  if (prp.z == vpd) return {ErrorCode::ProjectionReferencePointOnViewPlane, Matrix4(1.0)};
  if (map.projection == ProjectionType::Perspective && prp.z > B && prp.z < F)
    return {ErrorCode::ProjectionReferencePointBetweenPlanes, Matrix4(1.0)};

  const double sx = (vp.xmax - vp.xmin) / (map.umax - map.umin);
  const double sy = (vp.ymax - vp.ymin) / (map.vmax - map.vmin);
  const double cu = 0.5 * (map.umin + map.umax), cv = 0.5 * (map.vmin + map.vmax);
  Matrix4 m(0.0);
  if (map.projection == ProjectionType::Parallel) {
    // Oblique shear along PRP → window centre, then window → viewport; n = B → zmin, n = F → zmax.
    const double shu = (cu - prp.x) / (prp.z - vpd), shv = (cv - prp.y) / (prp.z - vpd);
    const double sz = (F == B) ? 0.0 : (vp.zmax - vp.zmin) / (F - B);
    entry(m, 0, 0) = sx;
    entry(m, 0, 2) = sx * shu;
    entry(m, 0, 3) = vp.xmin + sx * (-shu * vpd - map.umin);
    entry(m, 1, 1) = sy;
    entry(m, 1, 2) = sy * shv;
    entry(m, 1, 3) = vp.ymin + sy * (-shv * vpd - map.vmin);
    entry(m, 2, 2) = sz;
    entry(m, 2, 3) = vp.zmin - sz * B;
    entry(m, 3, 3) = 1.0;
    return {ErrorCode::None, m};
  }
  // Perspective: with w = (pn − n), u_p·w = u·d + pu·(vpd − n) where d = pn − vpd.
  const double pn = prp.z, d = pn - vpd;
  const double ox = vp.xmin - map.umin * sx, oy = vp.ymin - map.vmin * sy;
  // x·w = ox·w + sx·(u_p·w)
  entry(m, 0, 0) = sx * d;
  entry(m, 0, 2) = -sx * prp.x - ox;
  entry(m, 0, 3) = sx * prp.x * vpd + ox * pn;
  entry(m, 1, 1) = sy * d;
  entry(m, 1, 2) = -sy * prp.y - oy;
  entry(m, 1, 3) = sy * prp.y * vpd + oy * pn;
  // z·w = zmax·(pn − n) − k·(F − n), k = (zmax − zmin)(pn − B)/(F − B)
  const double k = (F == B) ? 0.0 : (vp.zmax - vp.zmin) * (pn - B) / (F - B);
  entry(m, 2, 2) = k - vp.zmax;
  entry(m, 2, 3) = vp.zmax * pn - k * F;
  entry(m, 3, 2) = -1.0;
  entry(m, 3, 3) = pn;
  // Normalise so that w = (pn − n)/(pn − B): w is 1 on the back plane.
  const double norm = pn - B;
  if (norm != 0.0) m /= norm;
  return {ErrorCode::None, m};
}

}  // namespace phigs
