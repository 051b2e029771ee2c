#pragma once
// What the single-threaded replay needs of a run's sensors: how to decode the captures, and the
// sensors' extrinsics in the body (IMU) frame. From lrodomd.yaml's `sensors:` section (read by
// the daemon's configuration loader), or straight from a simulated run's scenario.

#include <Eigen/Geometry>
#include <string>

#include "daemon/config/sensors_config.hpp"
#include "tools/bench/sensor_replay.hpp"
#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::bench {

struct SensorSetup {
  ReplayConfig replay;
  Eigen::Isometry3d body_from_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d body_from_radar = Eigen::Isometry3d::Identity();
};

// Throws std::runtime_error when the replay cannot read the sensors as configured (it reads one
// CAN log of one bus: the radar and the IMU must share it).
SensorSetup sensor_setup_of(const daemon::SensorsConfig& sensors);

// The same for a simulated run, straight from its scenario.
SensorSetup sensor_setup_of(const sim::Scenario& scenario);

}  // namespace lrodom::bench
