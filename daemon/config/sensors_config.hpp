#pragma once
// The `sensors:` section of lrodomd.yaml, the schema lrodom-sim writes beside a simulated run:
// what the drivers need to read and decode each sensor, and the sensors' extrinsics in the body
// (IMU) frame. Every key has a default except the LiDAR's and the radar's extrinsics: a mount
// has no sensible default, and a wrong one would only show as a drifting trajectory.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/common/enum_name.hpp"
#include "core/common/lidar_model.hpp"
#include "core/common/time.hpp"
#include "drivers/xsens/imu_sample_assembler.hpp"

namespace lrodom::daemon {

class YamlMap;

enum class LidarClock : std::uint8_t { kFree, kPps };
inline constexpr std::array<core::EnumName<LidarClock>, 2> kLidarClockNames{{
    {"free", LidarClock::kFree},
    {"pps", LidarClock::kPps},
}};

struct LidarSensorConfig {
  core::LidarModel model = core::LidarModel::kVlp16;
  // Checked against every data packet's own return-mode byte (a mismatch is counted): the
  // configuration says what the odometry was tuned for.
  core::ReturnMode return_mode = core::ReturnMode::kStrongest;
  // Datagrams from any other IPv4 address are dropped and counted; 0 (0.0.0.0) takes any.
  // Host byte order, as ReceivedDatagram::source_address.
  std::uint32_t source_address = 0;
  std::uint16_t data_port = 2368;      // Velodyne's default
  std::uint16_t position_port = 8308;  // position packets: PPS and NMEA status
  // The motor's set speed; a measured revolution rate more than 10 % off it is reported.
  double rpm = 600.0;
  double cut_azimuth_deg = 0.0;  // a revolution starts when the head passes this
  // free: no PPS, the sensor's clock is mapped onto the host base (offset and drift, as the
  // IMU's); pps: the sensor is synchronised (PPS and GPRMC), its times are used as they are.
  LidarClock clock = LidarClock::kFree;
  // Local address to bind and SO_RCVBUF request for the live socket.
  std::string bind_address = "0.0.0.0";
  std::uint32_t receive_buffer_bytes = 4U << 20;
  Eigen::Isometry3d body_from_lidar = Eigen::Isometry3d::Identity();
};

struct CanBusConfig {
  std::string interface;
  std::uint32_t bit_rate = 1'000'000;  // the bus's nominal rate, for its load and frame times
};

struct RadarSensorConfig {
  std::string interface = "can0";
  std::uint32_t base_id = 0x400;  // the target list's header id (layout v5)
  double cycle_rate_hz = 20.0;    // a cycle older than three periods makes the radar silent
  core::TimeNs latency_ns = 0;    // measurement to its list being queued on the bus
  // A LiDAR scan uses the cycles measured this long before its end or earlier, so that it does
  // not wait for a list still on the bus (the input merger's radar_lead_ns).
  core::TimeNs scan_lead_ns = 30'000'000;
  Eigen::Isometry3d body_from_radar = Eigen::Isometry3d::Identity();
};

struct ImuSensorConfig {
  std::string interface = "can0";
  double rate_hz = 200.0;  // the configured output rate; a longer gap is reported
  bool sends_sample_time = true;
  drivers::xsens::MtiCanIds ids;
  core::TimeNs latency_ns = 0;  // sample instant to its group being queued on the bus
};

struct SensorsConfig {
  LidarSensorConfig lidar;
  // Every CAN bus the sensors use; the radar's and the IMU's interfaces must be among them.
  // Without a `can:` list: the radar's and the IMU's interfaces at 1 Mbit/s.
  std::vector<CanBusConfig> can;
  RadarSensorConfig radar;
  ImuSensorConfig imu;

  // The index in `can` of a sensor's bus; can.size() when it is not listed.
  std::size_t bus_of(const std::string& interface) const;
};

// Reads `sensors` (the section's map) and checks it; throws ConfigError naming the key path,
// the value and what is allowed.
SensorsConfig read_sensors(YamlMap& sensors);

}  // namespace lrodom::daemon
