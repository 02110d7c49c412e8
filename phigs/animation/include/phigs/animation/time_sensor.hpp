#pragma once
/// \file The time sensor of X3D (TimeSensor): a clock that turns the animation time into a
/// fraction of its cycle. Evaluated as a pure function of the time, so that the animated
/// network at time T depends only on the program and T.
namespace phigs::animation {

/// X3D TimeSensor fields (times in seconds of animation time).
struct TimeSensor {
  double cycleInterval = 1.0;  ///< > 0
  double startTime = 0.0;
  double stopTime = 0.0;  ///< ignored when ≤ startTime
  bool loop = false;
  bool enabled = true;
  bool operator==(const TimeSensor&) const = default;
};

/// What a sensor has sent by time `now`.
struct TimeSensorState {
  bool started = false;    ///< it has sent events (now ≥ startTime and enabled): `fraction` holds
  bool active = false;     ///< isActive: still running at `now`
  double fraction = 0.0;   ///< fraction_changed, in [0, 1]
  double cycleTime = 0.0;  ///< cycleTime: when the current (or last) cycle began
  double time = 0.0;       ///< the time of its last event: now, or when it stopped
};

/// The sensor's outputs at `now`, as X3D's rules give them for ticks at every instant up to
/// `now`: fraction = (now − start)/cycle mod 1, except 1.0 at the end of each cycle; a sensor
/// that loops runs until stopTime (if it is after startTime), forever otherwise; one that does
/// not loop stops after one cycle (or at stopTime, if earlier), and its last fraction then holds.
/// Before startTime, or when disabled, it has sent nothing.
TimeSensorState evaluate(const TimeSensor& sensor, double now) noexcept;

}  // namespace phigs::animation
