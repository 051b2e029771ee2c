#pragma once
// What rt/lrodom/status says (idl/lrodom_msgs.idl), in plain C++: the publisher thread's part
// (the mode, the selector's figures, the stage latencies of the last second) and the supervisor's
// (sensors, counters), which the supervisor builds each second and hands to the publisher.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/common/time.hpp"

namespace lrodom::daemon {

struct SensorState {
  std::string sensor;  // lidar, radar, imu
  double rate_hz = 0.0;
  double last_seen_age_s = 0.0;
  bool silent = false;
};

struct SupervisorStatus {
  std::vector<SensorState> sensors;
  // As of the supervisor's last check (at most a second old).
  std::vector<std::pair<std::string, std::uint64_t>> counters;
  double scans_per_s = 0.0;  // over its last second, for systemd's STATUS=
  std::uint64_t overruns = 0;
};

struct StageLatency {
  std::string stage;  // radar, select, lio, core, scan_to_output
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  std::uint32_t scans = 0;
};

struct StatusReport {
  core::TimeNs stamp_ns = 0;  // the last scan's time
  std::uint8_t mode = 0;      // OdometryMode's value
  std::string mode_name;
  std::uint64_t scans = 0;  // outputs the publisher has had, this one included
  double scans_per_s = 0.0;  // over the window
  float match_ratio = 0.0f;
  std::uint32_t points_removed = 0;
  std::vector<StageLatency> latencies;
  SupervisorStatus supervisor;
};

}  // namespace lrodom::daemon
