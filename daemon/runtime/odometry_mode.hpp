#pragma once
// What the odometry is running on, as its users are told it (STATUS= for systemd, the status
// topic): read from one scan's output. The selector's choice (LiDAR, radar, hybrid) holds only
// when a measurement updated the filter; a scan that none did was carried by the IMU alone.

#include <array>
#include <cstdint>

#include "core/common/enum_name.hpp"
#include "core/lio/lio_output.hpp"

namespace lrodom::daemon {

// The values are the status message's (idl/lrodom_msgs.idl, Status_Constants).
enum class OdometryMode : std::uint8_t {
  kInitialising = 0,  // no pose yet: the filter waits for a still window or the radar
  kLidar = 1,
  kRadar = 2,
  kHybrid = 3,
  kImuOnly = 4,  // a pose, but neither points nor a radar velocity updated it this scan
  kFailed = 5,   // no pose, and not because it is starting: the state was lost
};

inline constexpr std::array<core::EnumName<OdometryMode>, 6> kOdometryModeNames{{
    {"initialising", OdometryMode::kInitialising},
    {"lidar", OdometryMode::kLidar},
    {"radar", OdometryMode::kRadar},
    {"hybrid", OdometryMode::kHybrid},
    {"imu-only", OdometryMode::kImuOnly},
    {"failed", OdometryMode::kFailed},
}};

// `previous`: the mode before this scan, kept through a scan the filter dropped as older than its
// time (no pose this scan, but nothing lost).
OdometryMode mode_of(const core::LioOutput& out, OdometryMode previous) noexcept;

}  // namespace lrodom::daemon
