#include <phigs/animation/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace phigs::animation {

namespace {

double dot(const Quaternion& a, const Quaternion& b) noexcept { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

Quaternion normalised(const Quaternion& q) noexcept {
  const double n = std::sqrt(dot(q, q));
  return n > 0 ? Quaternion(q.w / n, q.x / n, q.y / n, q.z / n) : Quaternion(1, 0, 0, 0);
}

/// log of a unit quaternion: the pure quaternion (0; θ·axis) with q = (cos θ; sin θ·axis).
Vector3 logUnit(const Quaternion& q) noexcept {
  const Vector3 v(q.x, q.y, q.z);
  const double s = std::sqrt(glm::dot(v, v));
  if (s < 1e-15) return Vector3(0.0);
  return v * (std::atan2(s, std::clamp(q.w, -1.0, 1.0)) / s);
}

/// exp of a pure quaternion (0; v): (cos |v|; sin |v| · v/|v|).
Quaternion expPure(const Vector3& v) noexcept {
  const double theta = std::sqrt(glm::dot(v, v));
  if (theta < 1e-15) return Quaternion(1, v.x, v.y, v.z);  // first order: stays a unit quaternion to 1e-30
  const double s = std::sin(theta) / theta;
  return Quaternion(std::cos(theta), v.x * s, v.y * s, v.z * s);
}

}  // namespace

Quaternion fromAxisAngle(const AxisAngle& r) noexcept {
  const double n = glm::length(r.axis);
  if (!(n > 0)) return Quaternion(1, 0, 0, 0);
  const Vector3 a = r.axis / n;
  const double s = std::sin(r.angle / 2);
  return Quaternion(std::cos(r.angle / 2), a.x * s, a.y * s, a.z * s);
}

AxisAngle toAxisAngle(const Quaternion& input) noexcept {
  Quaternion q = normalised(input);
  if (q.w < 0) q = Quaternion(-q.w, -q.x, -q.y, -q.z);  // angle in [0, π]
  const Vector3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-15) return {};
  return {v / s, 2 * std::atan2(s, q.w)};
}

Quaternion fromRotationMatrix(const Matrix4& m) noexcept {
  const auto e = [&m](int r, int c) { return entry(m, r, c); };
  const double trace = e(0, 0) + e(1, 1) + e(2, 2);
  Quaternion q;
  // Shepperd: divide by the largest of 4w², 4x², 4y², 4z², never by a small number.
  if (trace >= e(0, 0) && trace >= e(1, 1) && trace >= e(2, 2)) {
    const double s = 2 * std::sqrt(std::max(1 + trace, 0.0));
    q = Quaternion(s / 4, (e(2, 1) - e(1, 2)) / s, (e(0, 2) - e(2, 0)) / s, (e(1, 0) - e(0, 1)) / s);
  } else if (e(0, 0) >= e(1, 1) && e(0, 0) >= e(2, 2)) {
    const double s = 2 * std::sqrt(std::max(1 + e(0, 0) - e(1, 1) - e(2, 2), 0.0));
    q = Quaternion((e(2, 1) - e(1, 2)) / s, s / 4, (e(0, 1) + e(1, 0)) / s, (e(0, 2) + e(2, 0)) / s);
  } else if (e(1, 1) >= e(2, 2)) {
    const double s = 2 * std::sqrt(std::max(1 + e(1, 1) - e(0, 0) - e(2, 2), 0.0));
    q = Quaternion((e(0, 2) - e(2, 0)) / s, (e(0, 1) + e(1, 0)) / s, s / 4, (e(1, 2) + e(2, 1)) / s);
  } else {
    const double s = 2 * std::sqrt(std::max(1 + e(2, 2) - e(0, 0) - e(1, 1), 0.0));
    q = Quaternion((e(1, 0) - e(0, 1)) / s, (e(0, 2) + e(2, 0)) / s, (e(1, 2) + e(2, 1)) / s, s / 4);
  }
  return normalised(q);
}

Matrix4 rotationMatrix(const Quaternion& input) noexcept {
  const Quaternion q = normalised(input);
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  Matrix4 m(1.0);
  entry(m, 0, 0) = 1 - 2 * (y * y + z * z);
  entry(m, 0, 1) = 2 * (x * y - w * z);
  entry(m, 0, 2) = 2 * (x * z + w * y);
  entry(m, 1, 0) = 2 * (x * y + w * z);
  entry(m, 1, 1) = 1 - 2 * (x * x + z * z);
  entry(m, 1, 2) = 2 * (y * z - w * x);
  entry(m, 2, 0) = 2 * (x * z - w * y);
  entry(m, 2, 1) = 2 * (y * z + w * x);
  entry(m, 2, 2) = 1 - 2 * (x * x + y * y);
  return m;
}

Quaternion slerpArc(const Quaternion& a, const Quaternion& b, double u) noexcept {
  const double c = std::clamp(dot(a, b), -1.0, 1.0);
  if (c > 1 - 1e-9) {  // nearly equal: sin θ → 0
    return normalised(
        Quaternion(a.w + u * (b.w - a.w), a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.z + u * (b.z - a.z)));
  }
  const double theta = std::acos(c);
  const double s = std::sin(theta);
  const double ka = std::sin((1 - u) * theta) / s, kb = std::sin(u * theta) / s;
  return normalised(Quaternion(ka * a.w + kb * b.w, ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z));
}

Quaternion slerp(const Quaternion& a, const Quaternion& b, double u) noexcept {
  return slerpArc(a, dot(a, b) < 0 ? Quaternion(-b.w, -b.x, -b.y, -b.z) : b, u);
}

Quaternion squadInner(const Quaternion& prev, const Quaternion& q, const Quaternion& next) noexcept {
  const auto near = [&q](const Quaternion& p) { return dot(q, p) < 0 ? Quaternion(-p.w, -p.x, -p.y, -p.z) : p; };
  const Quaternion inverse = glm::conjugate(q);
  const Vector3 sum = logUnit(normalised(inverse * near(next))) + logUnit(normalised(inverse * near(prev)));
  return normalised(q * expPure(-sum / 4.0));
}

Quaternion squad(const Quaternion& q0, const Quaternion& q1, const Quaternion& s0, const Quaternion& s1,
                 double h) noexcept {
  return slerpArc(slerpArc(q0, q1, h), slerpArc(s0, s1, h), 2 * h * (1 - h));
}

double angleBetween(const Quaternion& a, const Quaternion& b) noexcept {
  return 2 * std::acos(std::clamp(std::abs(dot(normalised(a), normalised(b))), 0.0, 1.0));
}

}  // namespace phigs::animation
