#pragma once
// What the drivers need from lrodomd.yaml's `sensors:` section, in their own config types: one
// mapping for the daemon's driver threads and the bench's single-threaded replay alike.

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/time.hpp"
#include "daemon/config/runtime_config.hpp"
#include "daemon/config/sensors_config.hpp"
#include "drivers/capture/candump_reader.hpp"
#include "drivers/io/can_dispatcher.hpp"
#include "drivers/io/can_driver_thread.hpp"
#include "drivers/smartmicro/radar_cycle_assembler.hpp"
#include "drivers/velodyne/scan_assembler.hpp"
#include "drivers/xsens/imu_sample_assembler.hpp"

namespace lrodom::daemon {

struct DriverSettings {
  drivers::velodyne::ScanAssemblerConfig lidar;
  std::uint16_t lidar_data_port = 2368;
  std::uint16_t lidar_position_port = 8308;
  // The buses the radar and the IMU are on, in CanFrame::bus order: the radar's, then the
  // IMU's if it has its own.
  std::vector<std::string> can_interfaces = {"can0"};
  std::uint8_t radar_bus = 0;
  std::uint8_t imu_bus = 0;
  drivers::smartmicro::RadarCycleConfig radar;
  drivers::xsens::ImuSampleAssemblerConfig imu;
  // The merger's radar lead: a scan uses the radar cycles measured this long before its end or
  // earlier (sensors.radar.scan_lead_ms).
  core::TimeNs radar_lead_ns = 30'000'000;
  // The CAN log or bus read up to T holds every radar cycle measured and IMU sample taken by
  // T minus this: a radar list is on the bus for tens of milliseconds after its measurement.
  core::TimeNs can_lookahead_ns = 60'000'000;
};

DriverSettings driver_settings_of(const SensorsConfig& sensors);

// The CAN buses as the CAN thread's dispatchers take them (each with the decoders of the sensors
// on it) and as a candump log names them. can_bus_configs throws std::invalid_argument when the
// radar's or the IMU's bus is not among can_interfaces.
std::vector<drivers::io::CanBusConfig> can_bus_configs(const DriverSettings& drivers);
std::vector<drivers::capture::CandumpBus> candump_buses(const DriverSettings& drivers);
// The CAN thread's configuration: those buses and the look-ahead of its watermarks. Whether it
// waits for room and follows the clock is the caller's (replay or live).
drivers::io::CanDriverConfig can_driver_config(const DriverSettings& drivers);
// A LiDAR ring slot: room for the configured model's largest revolution.
core::LidarScan scan_slot_for(const DriverSettings& drivers);

// Throws ConfigError when the CAN streams' rings are too small for the look-ahead. The CAN
// thread is the producer of both: the radar's and the IMU's watermarks trail the log by the
// look-ahead, so the core takes an item only once the other stream has come that far. A ring
// that holds less than twice the look-ahead of its stream fills while the core waits for the
// other stream, and the CAN thread, waiting for room, never delivers it.
void check_ring_capacities(const RuntimeConfig& runtime, const SensorsConfig& sensors,
                           const DriverSettings& drivers);

}  // namespace lrodom::daemon
