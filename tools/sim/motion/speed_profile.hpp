#pragma once
// Distance along the path over time: standstill, a smooth start, cruise, a smooth stop,
// standstill.
//
// Each ramp is a smoothstep in speed, v = v_c (3 tau^2 - 2 tau^3) with tau in [0, 1] over the ramp,
// so the acceleration 6 v_c / T (tau - tau^2) is zero at both ends of the ramp: the distance is C2
// in time, and the specific force the IMU sees has no jumps. The peak acceleration is 1.5 v_c / T.

namespace lrodom::sim {

struct SpeedProfileConfig {
  double cruise_speed_mps = 1.0;
  double ramp_duration_s = 3.0;     // from standstill to cruise speed, and back
  double start_standstill_s = 0.0;  // standing still before moving
  double end_standstill_s = 0.0;    // standing still after arriving
};

struct ProgressState {
  double distance = 0.0;      // m along the path
  double speed = 0.0;         // m/s
  double acceleration = 0.0;  // m/s^2 along the path
};

class SpeedProfile {
 public:
  // Throws std::invalid_argument when a value is out of range or the path is shorter than the
  // two ramps need (cruise_speed * ramp_duration).
  SpeedProfile(const SpeedProfileConfig& config, double path_length_m);

  // t in seconds since the start of the profile; clamped to [0, duration()].
  ProgressState at(double t) const noexcept;

  double duration() const noexcept { return stop_end_ + config_.end_standstill_s; }

 private:
  SpeedProfileConfig config_;
  double length_;
  double ramp_up_end_;  // times in s since the start
  double stop_begin_;
  double stop_end_;
};

}  // namespace lrodom::sim
