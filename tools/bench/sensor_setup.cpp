#include "tools/bench/sensor_setup.hpp"

#include <cmath>
#include <stdexcept>

namespace lrodom::bench {
namespace {

// The merger's wait for the IMU sample past a scan's end (input_merger.hpp).
core::TimeNs two_periods(double rate_hz) { return std::llround(2e9 / rate_hz); }

}  // namespace

SensorSetup sensor_setup_of(const daemon::SensorsConfig& sensors) {
  if (sensors.imu.interface != sensors.radar.interface) {
    throw std::runtime_error("sensors.imu.interface: " + sensors.imu.interface +
                             ": the replay reads one CAN bus, the radar's (" +
                             sensors.radar.interface + ")");
  }
  SensorSetup out;
  out.replay.lidar.model = sensors.lidar.model;
  out.replay.lidar.cut_azimuth_deg = sensors.lidar.cut_azimuth_deg;
  out.replay.lidar_port = sensors.lidar.data_port;
  out.replay.can_interface = sensors.radar.interface;
  out.replay.radar.base_id = sensors.radar.base_id;
  out.replay.radar.latency_ns = sensors.radar.latency_ns;
  out.replay.imu.ids = sensors.imu.ids;
  out.replay.imu.latency_ns = sensors.imu.latency_ns;
  out.replay.imu.sensor_sends_sample_time = sensors.imu.sends_sample_time;
  out.replay.scan_wait_ns = two_periods(sensors.imu.rate_hz);
  out.body_from_lidar = sensors.lidar.body_from_lidar;
  out.body_from_radar = sensors.radar.body_from_radar;
  return out;
}

SensorSetup sensor_setup_of(const sim::Scenario& s) {
  SensorSetup out;
  out.replay.lidar.model = core::LidarModel::kVlp16;
  out.replay.lidar_port = s.lidar.data_destination.port;
  out.replay.can_interface = s.can_interface;
  out.replay.radar.base_id = s.radar.config.base_id;
  out.replay.radar.latency_ns = s.radar.config.frame_ready_delay_ns;
  out.replay.imu.latency_ns = s.imu.frame_ready_delay_ns;
  out.replay.scan_wait_ns = two_periods(s.imu.config.rate_hz);
  drivers::xsens::MtiCanIds& ids = out.replay.imu.ids;
  ids.sample_time = s.imu.sample_time_id;
  ids.group_counter = s.imu.group_counter_id;
  ids.status_word = s.imu.status_word_id;
  ids.quaternion = s.imu.quaternion_id;
  ids.rate_of_turn = s.imu.rate_of_turn_id;
  ids.acceleration = s.imu.acceleration_id;
  out.body_from_lidar = s.lidar.body_from_lidar;
  out.body_from_radar = s.radar.config.radar_in_body;
  return out;
}

}  // namespace lrodom::bench
