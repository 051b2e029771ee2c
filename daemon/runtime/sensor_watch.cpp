#include "daemon/runtime/sensor_watch.hpp"

#include <algorithm>
#include <cstdio>

namespace lrodom::daemon {
namespace {

constexpr std::chrono::milliseconds kLeastSilence{500};

std::chrono::nanoseconds three_periods(double rate_hz) {
  const auto periods = std::chrono::nanoseconds(static_cast<std::int64_t>(3e9 / rate_hz));
  return std::max<std::chrono::nanoseconds>(periods, kLeastSilence);
}

}  // namespace

SensorWatch::SensorWatch(const SensorsConfig& sensors, std::chrono::steady_clock::time_point now) {
  watched_[static_cast<std::size_t>(Sensor::kLidar)] =
      StillCounter(three_periods(sensors.lidar.rpm / 60), 0, now);
  watched_[static_cast<std::size_t>(Sensor::kRadar)] =
      StillCounter(three_periods(sensors.radar.cycle_rate_hz), 0, now);
  watched_[static_cast<std::size_t>(Sensor::kImu)] =
      StillCounter(three_periods(sensors.imu.rate_hz), 0, now);
}

std::vector<SensorChange> SensorWatch::check(const SensorCounts& counts,
                                             std::chrono::steady_clock::time_point now) {
  std::vector<SensorChange> changes;
  for (std::size_t i = 0; i < kSensors; ++i) {
    if (const auto c = watched_[i].update(counts.delivered[i], counts.ended[i], now)) {
      changes.push_back({static_cast<Sensor>(i), c->still, c->ended, c->still_for});
    }
  }
  return changes;
}

std::string describe(const SensorChange& c) {
  const double s = std::chrono::duration<double>(c.quiet_for).count();
  const char* name = c.sensor == Sensor::kLidar   ? "lidar"
                     : c.sensor == Sensor::kRadar ? "radar"
                                                  : "imu";
  char line[256];
  if (c.ended) {
    std::snprintf(line, sizeof line, "%s: its stream has ended after %.1f s of silence", name, s);
    return line;
  }
  if (!c.silent) {
    std::snprintf(line, sizeof line, "%s: delivering again after %.1f s of silence", name, s);
    return line;
  }
  const char* meaning =
      c.sensor == Sensor::kLidar ? "no scans, so no poses until it is back"
      : c.sensor == Sensor::kRadar
          ? "the odometry runs on the LiDAR and the IMU alone (no radar points, no Doppler)"
          : "the odometry has no motion between scans: its poses are not to be trusted";
  std::snprintf(line, sizeof line, "%s: nothing for %.1f s: %s", name, s, meaning);
  return line;
}

}  // namespace lrodom::daemon
