#pragma once
// The supervisor's part of the status topic, built once a second: each sensor's delivery rate
// over the last second, how long since it last delivered and whether it is silent (the sensor
// watch's verdict), and every counter of trouble and of work by its log name.

#include <chrono>
#include <optional>

#include "daemon/dds/status_report.hpp"
#include "daemon/runtime/runtime.hpp"
#include "daemon/runtime/sensor_watch.hpp"

namespace lrodom::daemon {

class SupervisorStatusBuilder {
 public:
  using Clock = std::chrono::steady_clock;

  SupervisorStatus build(const RuntimeSummary& summary, const SensorCounts& counts,
                         const SensorWatch& sensors, Clock::time_point now);

 private:
  struct Previous {
    SensorCounts counts;
    std::uint64_t scans = 0;
    Clock::time_point at;
  };
  std::optional<Previous> previous_;
};

}  // namespace lrodom::daemon
