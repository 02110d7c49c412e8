#include <phigs/animation/time_sensor.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace phigs::animation {

namespace {

/// X3D: f = frac((t − start)/cycle), but 1.0 where f = 0 after the start (a cycle's end).
double fractionAt(const TimeSensor& s, double t) noexcept {
  const double cycles = (t - s.startTime) / s.cycleInterval;
  const double f = cycles - std::floor(cycles);
  return f == 0 && t > s.startTime ? 1.0 : f;
}

}  // namespace

TimeSensorState evaluate(const TimeSensor& s, double now) noexcept {
  TimeSensorState out;
  if (!s.enabled || !(now >= s.startTime) || !(s.cycleInterval > 0)) return out;
  out.started = true;
  double end = std::numeric_limits<double>::infinity();
  if (!s.loop) end = s.startTime + s.cycleInterval;
  if (s.stopTime > s.startTime) end = std::min(end, s.stopTime);
  const double t = std::min(now, end);
  out.active = now < end;
  out.time = t;
  out.fraction = fractionAt(s, t);
  // The cycle that t ends (fraction 1) or lies in.
  double cycles = std::floor((t - s.startTime) / s.cycleInterval);
  if (out.fraction == 1.0 && cycles > 0) cycles -= 1;
  out.cycleTime = s.startTime + cycles * s.cycleInterval;
  return out;
}

}  // namespace phigs::animation
