#include "tools/bench/sensor_setup.hpp"

#include "daemon/config/lrodomd_config.hpp"

namespace lrodom::bench {

SensorSetup sensor_setup_of(const daemon::SensorsConfig& sensors) {
  SensorSetup out;
  out.drivers = daemon::driver_settings_of(sensors);
  out.body_from_lidar = sensors.lidar.body_from_lidar;
  out.body_from_radar = sensors.radar.body_from_radar;
  return out;
}

SensorSetup sensor_setup_of_run(const std::string& dir) {
  return sensor_setup_of(daemon::load_config(dir + "/lrodomd.yaml").sensors);
}

}  // namespace lrodom::bench
