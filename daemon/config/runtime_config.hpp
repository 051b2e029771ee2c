#pragma once
// The `runtime:` and `logging:` sections of lrodomd.yaml: how the daemon runs its threads (real-
// time priority, CPU set), whether it locks its memory, the core's per-scan budget, the rings'
// capacities, and how much it logs. Every key has a default; a refused privilege (SCHED_FIFO,
// mlockall without the rights) is a warning at start-up, not an error here.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/common/enum_name.hpp"
#include "core/common/time.hpp"

namespace lrodom::daemon {

class YamlMap;

struct ThreadConfig {
  int priority = 0;       // 0: the normal scheduler; 1..99: SCHED_FIFO at this priority
  std::vector<int> cpus;  // the CPUs it may run on; empty: any
};

struct RuntimeConfig {
  ThreadConfig lidar_thread;
  ThreadConfig can_thread;
  ThreadConfig core_thread;
  ThreadConfig publisher_thread;
  bool lock_memory = false;  // mlockall(MCL_CURRENT | MCL_FUTURE) once everything is allocated
  // A scan that takes the core longer than this is an overrun (counted; systemd's watchdog
  // is not petted at that check). A VLP-16 turns at 10 Hz: half its period.
  core::TimeNs scan_budget_ns = 50'000'000;
  // A thread whose heartbeat has not advanced for this long is stalled (logged; systemd's
  // watchdog stops being petted). Every loop beats at least once per driver poll (100 ms).
  core::TimeNs stall_after_ns = 1'000'000'000;
  // Ring capacities, powers of two. Scans are large (a slot holds a whole revolution).
  std::size_t lidar_ring = 4;
  std::size_t radar_ring = 64;
  std::size_t imu_ring = 1024;
  std::size_t pose_ring = 64;
};

enum class LogLevel : std::uint8_t { kTrace, kDebug, kInfo, kWarn, kError };
inline constexpr std::array<core::EnumName<LogLevel>, 5> kLogLevelNames{{
    {"trace", LogLevel::kTrace},
    {"debug", LogLevel::kDebug},
    {"info", LogLevel::kInfo},
    {"warn", LogLevel::kWarn},
    {"error", LogLevel::kError},
}};

struct LoggingConfig {
  LogLevel level = LogLevel::kInfo;
};

// Read `runtime` and `logging` (their maps, empty for the defaults); throw ConfigError naming
// the key path, the value and what is allowed.
RuntimeConfig read_runtime(YamlMap& runtime);
LoggingConfig read_logging(YamlMap& logging);

}  // namespace lrodom::daemon
