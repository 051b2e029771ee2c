#include "daemon/app/supervisor_status.hpp"

#include "daemon/app/trouble_counters.hpp"

namespace lrodom::daemon {
namespace {

constexpr const char* kSensorNames[kSensors] = {"lidar", "radar", "imu"};

}  // namespace

SupervisorStatus SupervisorStatusBuilder::build(const RuntimeSummary& summary,
                                                const SensorCounts& counts,
                                                const SensorWatch& sensors,
                                                Clock::time_point now) {
  SupervisorStatus s;
  const double period_s =
      previous_ ? std::chrono::duration<double>(now - previous_->at).count() : 0.0;
  const auto per_s = [&](std::uint64_t n, std::uint64_t before) {
    return period_s > 0.0 ? static_cast<double>(n - before) / period_s : 0.0;
  };
  for (std::size_t i = 0; i < kSensors; ++i) {
    const auto sensor = static_cast<Sensor>(i);
    SensorState state;
    state.sensor = kSensorNames[i];
    state.rate_hz = previous_ ? per_s(counts.delivered[i], previous_->counts.delivered[i]) : 0.0;
    state.last_seen_age_s =
        std::chrono::duration<double>(now - sensors.last_delivery(sensor)).count();
    state.silent = sensors.silent(sensor);
    s.sensors.push_back(std::move(state));
  }
  s.scans_per_s = previous_ ? per_s(summary.core.scans, previous_->scans) : 0.0;
  s.overruns = summary.core.overruns;
  const CoreStats& c = summary.core;
  s.counters = {{"core: scans", c.scans},
                {"core: partial scans left out", c.partial_scans},
                {"core: radar cycles", c.radar_cycles},
                {"core: IMU samples", c.imu_samples},
                {"core: scans without a radar cycle", c.pipeline.scans_without_radar},
                {"core: radar cycles overwritten before use", c.pipeline.radar_overwritten},
                {"core: IMU samples behind the filter", c.pipeline.imu_behind_filter}};
  for_each_trouble_counter(summary, [&](std::string_view name, std::uint64_t n) {
    s.counters.emplace_back(std::string(name), n);
  });
  previous_ = Previous{counts, summary.core.scans, now};
  return s;
}

}  // namespace lrodom::daemon
