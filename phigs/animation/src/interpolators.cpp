#include <phigs/animation/interpolators.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

namespace phigs::animation {

const char* toString(ValueType type) noexcept {
  switch (type) {
    case ValueType::Scalar:
      return "scalar";
    case ValueType::Vector:
      return "vector";
    case ValueType::Colour:
      return "colour";
    case ValueType::Rotation:
      return "rotation";
  }
  return "?";
}

ValueType typeOf(const Value& value) noexcept { return static_cast<ValueType>(value.index()); }

namespace {

/// Where a fraction falls: before the first key, after the last, or in segment [i, i+1] at s.
struct Segment {
  std::size_t index = 0;
  double s = 0;        // in [0, 1)
  bool atKey = false;  // clamped to key `index` (before the first or from the last key on)
};

Segment locate(const std::vector<double>& keys, double t) {
  if (keys.size() == 1 || t <= keys.front()) return {0, 0, true};
  if (t >= keys.back()) return {keys.size() - 1, 0, true};
  // keys[i] ≤ t < keys[i+1]; at a repeated key the last of the repeats: the right-hand value.
  const auto i = static_cast<std::size_t>(std::upper_bound(keys.begin(), keys.end(), t) - keys.begin()) - 1;
  return {i, (t - keys[i]) / (keys[i + 1] - keys[i]), false};
}

bool finite(const Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

[[noreturn]] void fail(const std::string& name, const std::string& why) { throw AnimationError(name + ": " + why); }

template <class Values>
void checkKeys(const std::string& name, const std::vector<double>& keys, const Values& values) {
  if (keys.empty()) fail(name, "an interpolator needs at least one key");
  if (values.size() != keys.size())
    fail(name,
         std::to_string(keys.size()) + " keys but " + std::to_string(values.size()) + " key values (one per key)");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (!std::isfinite(keys[i])) fail(name, "key " + std::to_string(i + 1) + " is not a finite number");
    if (i > 0 && keys[i] < keys[i - 1])
      fail(name, "keys must not decrease: key " + std::to_string(i + 1) + " (" + std::to_string(keys[i]) +
                     ") is less than the key before it (" + std::to_string(keys[i - 1]) + ")");
  }
}

template <class T>
T lerp(const T& a, const T& b, double s) {
  return a + (b - a) * s;
}

/// Kochanek–Bartels tangents at key i: DS (incoming, ends segment i−1) and DD (outgoing, starts
/// segment i), with the non-uniform spacing adjustment. End keys mirror their missing neighbour.
void tangents(const SplinePositionInterpolator& p, std::size_t i, Vector3& ds, Vector3& dd) {
  const auto& k = p.keys;
  const auto& v = p.values;
  const std::size_t n = k.size();
  const Vector3 prev = i > 0 ? v[i - 1] : 2.0 * v[0] - v[1];
  const Vector3 next = i + 1 < n ? v[i + 1] : 2.0 * v[n - 1] - v[n - 2];
  const double tPrev = i > 0 ? k[i - 1] : 2 * k[0] - k[1];
  const double tNext = i + 1 < n ? k[i + 1] : 2 * k[n - 1] - k[n - 2];
  const SplineParameters q = p.parameters.empty() ? SplineParameters{} : p.parameters[i];
  const double t = q.tension, c = q.continuity, b = q.bias;
  const Vector3 in = v[i] - prev, out = next - v[i];
  ds = ((1 - t) * (1 + b) * (1 - c) / 2) * in + ((1 - t) * (1 - b) * (1 + c) / 2) * out;
  dd = ((1 - t) * (1 + b) * (1 + c) / 2) * in + ((1 - t) * (1 - b) * (1 - c) / 2) * out;
  const double nIn = k[i] - tPrev, nOut = tNext - k[i];
  if (nIn + nOut > 0) {
    ds *= 2 * nIn / (nIn + nOut);
    dd *= 2 * nOut / (nIn + nOut);
  }
}

Vector3 spline(const SplinePositionInterpolator& p, const Segment& g) {
  if (g.atKey) return p.values[g.index];
  const std::size_t i = g.index;
  if (p.keys[i + 1] == p.keys[i]) return p.values[i + 1];
  Vector3 ds0, dd0, ds1, dd1;
  tangents(p, i, ds0, dd0);
  tangents(p, i + 1, ds1, dd1);
  const double s = g.s, s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p.values[i] + (s3 - 2 * s2 + s) * dd0 + (-2 * s3 + 3 * s2) * p.values[i + 1] +
         (s3 - s2) * ds1;
}

Colour hsvLerp(const Colour& a, const Colour& b, double s) {
  Vector3 ha = hsvFromRgb(a), hb = hsvFromRgb(b);
  if (ha.y == 0) ha.x = hb.x;  // a grey has no hue: take the other's
  if (hb.y == 0) hb.x = ha.x;
  double dh = hb.x - ha.x;
  if (dh > 0.5) dh -= 1;  // the shorter way round
  if (dh < -0.5) dh += 1;
  double h = ha.x + s * dh;
  h -= std::floor(h);
  return rgbFromHsv({h, lerp(ha.y, hb.y, s), lerp(ha.z, hb.z, s)});
}

}  // namespace

Vector3 hsvFromRgb(const Colour& c) noexcept {
  const double mx = std::max({c.red, c.green, c.blue}), mn = std::min({c.red, c.green, c.blue});
  const double d = mx - mn;
  double h = 0;
  if (d > 0) {
    if (mx == c.red)
      h = (c.green - c.blue) / d;
    else if (mx == c.green)
      h = 2 + (c.blue - c.red) / d;
    else
      h = 4 + (c.red - c.green) / d;
    h /= 6;
    if (h < 0) h += 1;
  }
  return {h, mx > 0 ? d / mx : 0.0, mx};
}

Colour rgbFromHsv(const Vector3& hsv) noexcept {
  const double h = (hsv.x - std::floor(hsv.x)) * 6, s = hsv.y, v = hsv.z;
  const int sector = static_cast<int>(h) % 6;
  const double f = h - std::floor(h);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  switch (sector) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

Quaternion fromRollPitchYaw(const Vector3& rpy) noexcept {
  return fromAxisAngle({{0, 0, 1}, rpy.z}) * fromAxisAngle({{0, 1, 0}, rpy.y}) * fromAxisAngle({{1, 0, 0}, rpy.x});
}

Interpolator makeInterpolator(Interpolator interpolator, const std::string& name) {
  std::visit(
      [&](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, EulerOrientationInterpolator>) {
          checkKeys(name, p.keys, p.rollPitchYaw);
          for (const Vector3& v : p.rollPitchYaw)
            if (!finite(v)) fail(name, "a roll-pitch-yaw key value is not finite");
        } else {
          checkKeys(name, p.keys, p.values);
          for (const auto& v : p.values) {
            if constexpr (std::is_same_v<std::decay_t<decltype(v)>, double>) {
              if (!std::isfinite(v)) fail(name, "a key value is not finite");
            } else if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Vector3>) {
              if (!finite(v)) fail(name, "a key value is not finite");
            } else if constexpr (std::is_same_v<std::decay_t<decltype(v)>, Colour>) {
              for (double c : {v.red, v.green, v.blue})
                if (!(c >= 0 && c <= 1)) fail(name, "colour components must be from 0 to 1");
            } else {  // AxisAngle
              if (!finite(v.axis) || !std::isfinite(v.angle)) fail(name, "a rotation key value is not finite");
              if (glm::length(v.axis) == 0) fail(name, "a rotation key value has a zero axis");
            }
          }
          if constexpr (std::is_same_v<T, SplinePositionInterpolator>) {
            if (!p.parameters.empty() && p.parameters.size() != p.keys.size())
              fail(name, std::to_string(p.keys.size()) + " keys but " + std::to_string(p.parameters.size()) +
                             " tension/continuity/bias triples (none, or one per key)");
            for (const SplineParameters& q : p.parameters)
              for (double x : {q.tension, q.continuity, q.bias})
                if (!(x >= -1 && x <= 1)) fail(name, "tension, continuity and bias must be from -1 to 1");
          }
        }
      },
      interpolator);
  return interpolator;
}

ValueType outputType(const Interpolator& interpolator) noexcept {
  return std::visit(
      [](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, ScalarInterpolator>)
          return ValueType::Scalar;
        else if constexpr (std::is_same_v<T, PositionInterpolator> || std::is_same_v<T, SplinePositionInterpolator>)
          return ValueType::Vector;
        else if constexpr (std::is_same_v<T, ColourInterpolator>)
          return ValueType::Colour;
        else
          return ValueType::Rotation;
      },
      interpolator);
}

Value evaluate(const Interpolator& interpolator, double fraction) {
  return std::visit(
      [fraction](const auto& p) -> Value {
        using T = std::decay_t<decltype(p)>;
        const Segment g = locate(p.keys, fraction);
        if constexpr (std::is_same_v<T, EulerOrientationInterpolator>) {
          const auto& v = p.rollPitchYaw;
          return fromRollPitchYaw(g.atKey ? v[g.index] : lerp(v[g.index], v[g.index + 1], g.s));
        } else if constexpr (std::is_same_v<T, SplinePositionInterpolator>) {
          return spline(p, g);
        } else if constexpr (std::is_same_v<T, OrientationInterpolator>) {
          const auto& v = p.values;
          if (g.atKey) return fromAxisAngle(v[g.index]);
          return slerp(fromAxisAngle(v[g.index]), fromAxisAngle(v[g.index + 1]), g.s);
        } else if constexpr (std::is_same_v<T, SquadOrientationInterpolator>) {
          // Keys brought into one hemisphere, each next to the one before it, then squad.
          std::vector<Quaternion> q;
          q.reserve(p.values.size());
          for (const AxisAngle& a : p.values) {
            Quaternion k = fromAxisAngle(a);
            if (!q.empty() && glm::dot(q.back(), k) < 0) k = -k;
            q.push_back(k);
          }
          if (g.atKey) return q[g.index];
          const std::size_t i = g.index, n = q.size();
          const Quaternion s0 = i == 0 ? q[0] : squadInner(q[i - 1], q[i], q[i + 1]);
          const Quaternion s1 = i + 2 >= n ? q[n - 1] : squadInner(q[i], q[i + 1], q[i + 2]);
          return squad(q[i], q[i + 1], s0, s1, g.s);
        } else if constexpr (std::is_same_v<T, ColourInterpolator>) {
          const auto& v = p.values;
          return g.atKey ? v[g.index] : hsvLerp(v[g.index], v[g.index + 1], g.s);
        } else {
          const auto& v = p.values;
          return g.atKey ? v[g.index] : lerp(v[g.index], v[g.index + 1], g.s);
        }
      },
      interpolator);
}

}  // namespace phigs::animation
