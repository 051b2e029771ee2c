#pragma once
// What the single-threaded replay needs of a run's sensors: how to decode the captures, and the
// sensors' extrinsics in the body (IMU) frame, from lrodomd.yaml's `sensors:` section (read by
// the daemon's configuration loader): one mapping for the daemon, recorded captures and
// simulated runs.

#include <Eigen/Geometry>
#include <string>

#include "daemon/config/sensors_config.hpp"
#include "daemon/config/driver_settings.hpp"

namespace lrodom::bench {

struct SensorSetup {
  daemon::DriverSettings drivers;
  Eigen::Isometry3d body_from_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d body_from_radar = Eigen::Isometry3d::Identity();
};

SensorSetup sensor_setup_of(const daemon::SensorsConfig& sensors);

// A simulated run's: the lrodomd.yaml lrodom-sim wrote beside its captures, read by the daemon's
// loader, as the daemon would read it. Throws ConfigError naming the file and the key.
SensorSetup sensor_setup_of_run(const std::string& dir);

}  // namespace lrodom::bench
