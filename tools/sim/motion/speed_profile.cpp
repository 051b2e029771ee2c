#include "tools/sim/motion/speed_profile.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lrodom::sim {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("motion." + what); }

std::string text(double v) { return std::to_string(v); }

}  // namespace

SpeedProfile::SpeedProfile(const SpeedProfileConfig& config, double path_length_m) {
  if (!(config.cruise_speed_mps > 0.0)) {
    fail("cruise_speed: " + text(config.cruise_speed_mps) + " is not a speed (> 0 m/s)");
  }
  if (!(config.ramp_duration_s > 0.0)) {
    fail("ramp_duration: " + text(config.ramp_duration_s) + " is not a duration (> 0 s)");
  }
  if (!(config.start_standstill_s >= 0.0) || !(config.end_standstill_s >= 0.0)) {
    fail("start_standstill/end_standstill: must be >= 0 s");
  }
  phases_.push_back({0.0, 0.0, 0.0, 0.0, 0.0});
  append(config.start_standstill_s, 0.0);
  append(config.ramp_duration_s, config.cruise_speed_mps);
  for (std::size_t i = 0; i < config.changes.size(); ++i) {
    const SpeedChange& c = config.changes[i];
    const std::string name = "changes[" + std::to_string(i) + "]";
    if (!(c.speed_mps > 0.0)) fail(name + ".speed: " + text(c.speed_mps) + " is not > 0 m/s");
    if (!(c.ramp_s > 0.0)) fail(name + ".ramp: " + text(c.ramp_s) + " is not > 0 s");
    const Phase& last = phases_.back();
    const double reached = last.end_distance();
    if (!(c.start_m >= reached)) {
      fail(name + ".start: " + text(c.start_m) + " m lies before " + text(reached) +
           " m, where the previous ramp ends");
    }
    append((c.start_m - reached) / last.v1, last.v1);
    append(c.ramp_s, c.speed_mps);
  }
  // The stop ramp ends at the path's end.
  const Phase& last = phases_.back();
  const double reached = last.end_distance();
  const double stop_length = 0.5 * last.v1 * config.ramp_duration_s;
  if (path_length_m < reached + stop_length) {
    fail("path of " + text(path_length_m) + " m is shorter than the " +
         text(reached + stop_length) + " m the ramps and speed changes need");
  }
  append((path_length_m - stop_length - reached) / last.v1, last.v1);
  append(config.ramp_duration_s, 0.0);
  append(config.end_standstill_s, 0.0);
  phases_.erase(phases_.begin());  // the seed
}

void SpeedProfile::append(double duration, double v1) {
  const Phase& last = phases_.back();
  phases_.push_back({last.t1, last.t1 + duration, last.end_distance(), last.v1, v1});
}

double SpeedProfile::duration() const noexcept { return phases_.back().t1; }

ProgressState SpeedProfile::at(double t) const noexcept {
  t = std::clamp(t, 0.0, duration());
  // The phase holding t: the first whose end is at or past it.
  const auto it = std::lower_bound(phases_.begin(), phases_.end(), t,
                                   [](const Phase& p, double time) { return p.t1 < time; });
  const Phase& p = it == phases_.end() ? phases_.back() : *it;
  const double span = p.t1 - p.t0;
  if (span <= 0.0) return {p.d0, p.v1, 0.0};
  const double tau = std::clamp((t - p.t0) / span, 0.0, 1.0);
  const double dv = p.v1 - p.v0;
  return {p.d0 + p.v0 * span * tau + dv * span * tau * tau * tau * (1.0 - 0.5 * tau),
          p.v0 + dv * tau * tau * (3.0 - 2.0 * tau), 6.0 * dv / span * tau * (1.0 - tau)};
}

}  // namespace lrodom::sim
