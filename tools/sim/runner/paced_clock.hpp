#pragma once
// The instants at which a sensor that paces itself by its own clock emits: every `period` of
// sensor time, starting at the first multiple of the period at or after the run's start, mapped
// back onto true time through the sensor's SensorClock.

#include "core/common/time.hpp"
#include "tools/sim/motion/sensor_clock.hpp"

namespace lrodom::sim {

class PacedClock {
 public:
  PacedClock(const SensorClock& clock, core::TimeNs period_ns, core::TimeNs start_true_ns) noexcept
      : clock_(clock), period_ns_(period_ns) {
    const core::TimeNs s = clock_.to_sensor(start_true_ns);
    // Ceiling division, valid for negative sensor times too.
    first_ = (s / period_ns_ + (s % period_ns_ > 0 ? 1 : 0)) * period_ns_;
  }

  core::TimeNs sensor_time() const noexcept { return first_ + index_ * period_ns_; }
  core::TimeNs true_time() const noexcept { return clock_.to_true(sensor_time()); }
  std::int64_t index() const noexcept { return index_; }
  void advance() noexcept { ++index_; }

 private:
  SensorClock clock_;
  core::TimeNs period_ns_;
  core::TimeNs first_ = 0;
  std::int64_t index_ = 0;
};

}  // namespace lrodom::sim
