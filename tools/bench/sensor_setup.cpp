#include "tools/bench/sensor_setup.hpp"

namespace lrodom::bench {

SensorSetup sensor_setup_of(const daemon::SensorsConfig& sensors) {
  SensorSetup out;
  out.replay.drivers = daemon::driver_settings_of(sensors);
  out.body_from_lidar = sensors.lidar.body_from_lidar;
  out.body_from_radar = sensors.radar.body_from_radar;
  return out;
}

SensorSetup sensor_setup_of(const sim::Scenario& s) {
  SensorSetup out;
  daemon::DriverSettings& d = out.replay.drivers;
  d.lidar.model = core::LidarModel::kVlp16;
  // As lrodom-sim writes it into lrodomd.yaml (`clock: free` unless the sensor has GPS).
  if (!s.lidar.gps) d.lidar.host_clock = drivers::velodyne::free_running_lidar_clock();
  d.lidar_data_port = s.lidar.data_destination.port;
  d.can_interfaces = {s.can_interface};
  d.radar.base_id = s.radar.config.base_id;
  d.radar.latency_ns = s.radar.config.frame_ready_delay_ns;
  d.imu.latency_ns = s.imu.frame_ready_delay_ns;
  d.scan_wait_ns = daemon::scan_wait_for(s.imu.config.rate_hz);
  drivers::xsens::MtiCanIds& ids = d.imu.ids;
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
