#pragma once
// Distance along the path over time: standstill, a smooth start, cruise, any number of smooth
// speed changes (braking for a bend, accelerating out of it), a smooth stop, standstill.
//
// Each ramp is a smoothstep in speed, v = v0 + (v1 - v0) (3 tau^2 - 2 tau^3) with tau in [0, 1]
// over the ramp's duration T, so the acceleration 6 (v1 - v0) / T (tau - tau^2) is zero at both
// ends of the ramp: the distance is C2 in time, and the specific force the IMU sees has no jumps.
// The peak acceleration is 1.5 |v1 - v0| / T, and a ramp covers (v0 + v1) T / 2.

#include <vector>

namespace lrodom::sim {

// From distance start_m along the path, the speed ramps to speed_mps over ramp_s.
struct SpeedChange {
  double start_m = 0.0;
  double speed_mps = 1.0;
  double ramp_s = 3.0;
};

struct SpeedProfileConfig {
  double cruise_speed_mps = 1.0;
  double ramp_duration_s = 3.0;      // from standstill to cruise speed, and back
  double start_standstill_s = 0.0;   // standing still before moving
  double end_standstill_s = 0.0;     // standing still after arriving
  std::vector<SpeedChange> changes;  // in order along the path, none overlapping the next
};

struct ProgressState {
  double distance = 0.0;      // m along the path
  double speed = 0.0;         // m/s
  double acceleration = 0.0;  // m/s^2 along the path
};

class SpeedProfile {
 public:
  // Throws std::invalid_argument when a value is out of range, the changes overlap or are out of
  // order, or the path is too short for the ramps.
  SpeedProfile(const SpeedProfileConfig& config, double path_length_m);

  // t in seconds since the start of the profile; clamped to [0, duration()].
  ProgressState at(double t) const noexcept;

  double duration() const noexcept;

 private:
  // One piece of the profile: a smoothstep ramp from v0 to v1 over [t0, t1] (v0 == v1: cruise or
  // standstill), starting at distance d0.
  struct Phase {
    double t0, t1, d0, v0, v1;
    double end_distance() const noexcept { return d0 + 0.5 * (v0 + v1) * (t1 - t0); }
  };
  void append(double duration, double v1);

  std::vector<Phase> phases_;
};

}  // namespace lrodom::sim
