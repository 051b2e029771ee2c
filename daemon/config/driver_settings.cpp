#include "daemon/config/driver_settings.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "daemon/config/config_error.hpp"

namespace lrodom::daemon {

DriverSettings driver_settings_of(const SensorsConfig& sensors) {
  DriverSettings out;
  out.lidar.model = sensors.lidar.model;
  out.lidar.cut_azimuth_deg = sensors.lidar.cut_azimuth_deg;
  if (sensors.lidar.clock == LidarClock::kFree) {
    out.lidar.host_clock = drivers::velodyne::free_running_lidar_clock();
  }
  out.lidar_data_port = sensors.lidar.data_port;
  out.lidar_position_port = sensors.lidar.position_port;
  out.can_interfaces = {sensors.radar.interface};
  if (sensors.imu.interface != sensors.radar.interface) {
    out.can_interfaces.push_back(sensors.imu.interface);
    out.imu_bus = 1;
  }
  out.radar.base_id = sensors.radar.base_id;
  out.radar.latency_ns = sensors.radar.latency_ns;
  out.imu.ids = sensors.imu.ids;
  out.imu.latency_ns = sensors.imu.latency_ns;
  out.imu.sensor_sends_sample_time = sensors.imu.sends_sample_time;
  out.radar_lead_ns = sensors.radar.scan_lead_ns;
  return out;
}

std::vector<drivers::io::CanBusConfig> can_bus_configs(const DriverSettings& d) {
  if (d.radar_bus >= d.can_interfaces.size() || d.imu_bus >= d.can_interfaces.size()) {
    throw std::invalid_argument("DriverSettings: the radar's bus " + std::to_string(d.radar_bus) +
                                " or the IMU's " + std::to_string(d.imu_bus) + " is not one of " +
                                std::to_string(d.can_interfaces.size()));
  }
  std::vector<drivers::io::CanBusConfig> buses(d.can_interfaces.size());
  for (std::size_t i = 0; i < buses.size(); ++i) buses[i].bus = static_cast<std::uint8_t>(i);
  buses[d.radar_bus].radar = d.radar;
  buses[d.imu_bus].imu = d.imu;
  return buses;
}

std::vector<drivers::capture::CandumpBus> candump_buses(const DriverSettings& d) {
  std::vector<drivers::capture::CandumpBus> buses;
  for (std::size_t i = 0; i < d.can_interfaces.size(); ++i) {
    buses.push_back({d.can_interfaces[i], static_cast<std::uint8_t>(i)});
  }
  return buses;
}

drivers::io::CanDriverConfig can_driver_config(const DriverSettings& d) {
  drivers::io::CanDriverConfig c;
  c.buses = can_bus_configs(d);
  c.watermark_lookahead_ns = d.can_lookahead_ns;
  return c;
}

core::LidarScan scan_slot_for(const DriverSettings& d) {
  return core::LidarScan(drivers::velodyne::ScanAssembler::worst_case_points(
      d.lidar.model.value_or(core::LidarModel::kUnknown)));
}

namespace {

// Items a stream brings in twice the look-ahead, rounded up.
std::size_t items_in_two_lookaheads(double rate_hz, core::TimeNs lookahead_ns) {
  // Less a hair, so that 2 x 200 Hz x 60 ms is 24 rather than 24.000000000000004 rounded up.
  const double items = 2.0 * rate_hz * static_cast<double>(lookahead_ns) / 1e9;
  return static_cast<std::size_t>(std::ceil(items - 1e-9));
}

void check_ring(const char* key, std::size_t capacity, double rate_hz, const char* stream,
                core::TimeNs lookahead_ns) {
  const std::size_t least = items_in_two_lookaheads(rate_hz, lookahead_ns) + 1;
  if (capacity >= least) return;
  throw ConfigError(std::string(key) + ": " + std::to_string(capacity) +
                    " is not allowed (at least " + std::to_string(least) + ": the " + stream +
                    "'s rate over twice the CAN look-ahead of " +
                    std::to_string(lookahead_ns / 1'000'000) + " ms)");
}

}  // namespace

void check_ring_capacities(const RuntimeConfig& runtime, const SensorsConfig& sensors,
                           const DriverSettings& drivers) {
  check_ring("runtime.rings.imu_samples", runtime.imu_ring, sensors.imu.rate_hz, "IMU",
             drivers.can_lookahead_ns);
  check_ring("runtime.rings.radar_cycles", runtime.radar_ring, sensors.radar.cycle_rate_hz,
             "radar", drivers.can_lookahead_ns);
}

}  // namespace lrodom::daemon
