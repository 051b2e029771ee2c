#include "tools/sim/motion/speed_profile.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lrodom::sim {

SpeedProfile::SpeedProfile(const SpeedProfileConfig& config, double path_length_m)
    : config_(config), length_(path_length_m) {
  if (!(config.cruise_speed_mps > 0.0)) {
    throw std::invalid_argument("motion.cruise_speed: " + std::to_string(config.cruise_speed_mps) +
                                " is not a speed (> 0 m/s)");
  }
  if (!(config.ramp_duration_s > 0.0)) {
    throw std::invalid_argument("motion.ramp_duration: " + std::to_string(config.ramp_duration_s) +
                                " is not a duration (> 0 s)");
  }
  if (!(config.start_standstill_s >= 0.0) || !(config.end_standstill_s >= 0.0)) {
    throw std::invalid_argument("motion.start_standstill/end_standstill: must be >= 0 s");
  }
  // Each ramp covers v_c T / 2.
  const double ramps_length = config.cruise_speed_mps * config.ramp_duration_s;
  if (path_length_m < ramps_length) {
    throw std::invalid_argument("motion: path of " + std::to_string(path_length_m) +
                                " m is shorter than the " + std::to_string(ramps_length) +
                                " m the start and stop ramps need");
  }
  ramp_up_end_ = config.start_standstill_s + config.ramp_duration_s;
  stop_begin_ = ramp_up_end_ + (path_length_m - ramps_length) / config.cruise_speed_mps;
  stop_end_ = stop_begin_ + config.ramp_duration_s;
}

ProgressState SpeedProfile::at(double t) const noexcept {
  const double v = config_.cruise_speed_mps;
  const double ramp = config_.ramp_duration_s;
  const double ramp_length = 0.5 * v * ramp;
  t = std::clamp(t, 0.0, duration());
  if (t <= config_.start_standstill_s) return {0.0, 0.0, 0.0};
  if (t < ramp_up_end_) {
    const double tau = (t - config_.start_standstill_s) / ramp;
    return {v * ramp * tau * tau * tau * (1.0 - 0.5 * tau), v * tau * tau * (3.0 - 2.0 * tau),
            6.0 * v / ramp * tau * (1.0 - tau)};
  }
  if (t <= stop_begin_) return {ramp_length + v * (t - ramp_up_end_), v, 0.0};
  if (t < stop_end_) {
    const double tau = (t - stop_begin_) / ramp;
    const double distance_before = length_ - ramp_length;
    return {distance_before + v * ramp * tau * (1.0 - tau * tau * (1.0 - 0.5 * tau)),
            v * (1.0 - tau * tau * (3.0 - 2.0 * tau)), -6.0 * v / ramp * tau * (1.0 - tau)};
  }
  return {length_, 0.0, 0.0};
}

}  // namespace lrodom::sim
