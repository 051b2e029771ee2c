#include "daemon/config/driver_settings.hpp"

#include <cmath>

#include "daemon/config/config_error.hpp"

namespace lrodom::daemon {

DriverSettings driver_settings_of(const SensorsConfig& sensors) {
  if (sensors.imu.interface != sensors.radar.interface) {
    throw ConfigError("sensors.imu.interface: " + sensors.imu.interface +
                      " is not allowed (the radar's bus, " + sensors.radar.interface +
                      ": the CAN path reads one bus)");
  }
  DriverSettings out;
  out.lidar.model = sensors.lidar.model;
  out.lidar.cut_azimuth_deg = sensors.lidar.cut_azimuth_deg;
  out.lidar_data_port = sensors.lidar.data_port;
  out.lidar_position_port = sensors.lidar.position_port;
  out.can_interface = sensors.radar.interface;
  out.radar.base_id = sensors.radar.base_id;
  out.radar.latency_ns = sensors.radar.latency_ns;
  out.imu.ids = sensors.imu.ids;
  out.imu.latency_ns = sensors.imu.latency_ns;
  out.imu.sensor_sends_sample_time = sensors.imu.sends_sample_time;
  out.scan_wait_ns = std::llround(2e9 / sensors.imu.rate_hz);
  return out;
}

}  // namespace lrodom::daemon
