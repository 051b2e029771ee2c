#pragma once
// A sensor's own clock against true time: it reads true time plus a constant offset, and runs
// fast or slow by a constant rate error (drift) counted from a reference instant:
//
//   sensor(t) = t + offset_ns + drift_ppm * 1e-6 * (t - reference_ns)
//
// Free-running oscillators of sensors are specified in tens of ppm; the offset stands for a clock
// set from elsewhere at power-up. The daemon has to estimate both (docs/clock_mapping.md), so the
// simulator puts both in. A sensor that paces its output by its own clock (the IMU's sample
// period, the radar's cycle) emits at sensor times k * period: to_true() gives the true instants.

#include <cmath>

#include "core/common/time.hpp"

namespace lrodom::sim {

struct SensorClock {
  core::TimeNs offset_ns = 0;
  double drift_ppm = 0.0;
  core::TimeNs reference_ns = 0;

  core::TimeNs to_sensor(core::TimeNs true_ns) const noexcept {
    const double drift = drift_ppm * 1e-6 * static_cast<double>(true_ns - reference_ns);
    return true_ns + offset_ns + static_cast<core::TimeNs>(std::llround(drift));
  }

  // The inverse of to_sensor, rounded to the nearest nanosecond. Only the drift's small share
  // goes through a double, so times far from the reference (epoch times against reference 0)
  // keep their nanoseconds, and without drift the inverse is exact.
  core::TimeNs to_true(core::TimeNs sensor_ns) const noexcept {
    const core::TimeNs elapsed = sensor_ns - offset_ns - reference_ns;
    const double d = drift_ppm * 1e-6;
    return reference_ns + elapsed -
           static_cast<core::TimeNs>(std::llround(static_cast<double>(elapsed) * d / (1.0 + d)));
  }
};

}  // namespace lrodom::sim
