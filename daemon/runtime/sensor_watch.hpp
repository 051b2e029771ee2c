#pragma once
// The supervisor's view of the sensors. A sensor that has delivered nothing (LiDAR packets,
// radar cycles, IMU samples) for three of its periods, and at least half a second so that a
// loaded machine's jitter is not taken for silence, is silent; it is back as soon as its count
// moves. A stream that has ended (a paced replay's capture) is not watched any more. The change
// and what it costs the odometry are logged by the supervisor and go in the status topic.

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "daemon/config/sensors_config.hpp"
#include "daemon/runtime/still_counter.hpp"

namespace lrodom::daemon {

enum class Sensor : std::uint8_t { kLidar, kRadar, kImu };
inline constexpr std::size_t kSensors = 3;

struct SensorChange {
  Sensor sensor = Sensor::kLidar;
  bool silent = false;  // it has just fallen silent; false: it is no longer silent
  bool ended = false;   // no longer silent because its stream has ended, not because it is back
  std::chrono::nanoseconds quiet_for{0};  // how long it had delivered nothing
};

// What each sensor has delivered so far, and whether its stream has ended; by Sensor.
struct SensorCounts {
  std::array<std::uint64_t, kSensors> delivered{};
  std::array<bool, kSensors> ended{};
};

class SensorWatch {
 public:
  SensorWatch(const SensorsConfig& sensors, std::chrono::steady_clock::time_point now);

  // The sensors that have fallen silent or come back since the last check, LiDAR first.
  std::vector<SensorChange> check(const SensorCounts& counts,
                                  std::chrono::steady_clock::time_point now);

  bool silent(Sensor s) const noexcept { return watched_[static_cast<std::size_t>(s)].still(); }
  std::chrono::nanoseconds silence_limit(Sensor s) const noexcept {
    return watched_[static_cast<std::size_t>(s)].limit();
  }
  // When a check last saw its count move: its last delivery, to a check's period.
  std::chrono::steady_clock::time_point last_delivery(Sensor s) const noexcept {
    return watched_[static_cast<std::size_t>(s)].moved_at();
  }

 private:
  std::array<StillCounter, kSensors> watched_{};
};

// The log line for a change: the sensor, how long, and what it means for the odometry.
std::string describe(const SensorChange& change);

}  // namespace lrodom::daemon
