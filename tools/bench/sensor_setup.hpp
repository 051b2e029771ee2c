#pragma once
// The sensors of a recorded run, from the `sensors:` section of an lrodomd configuration (the
// section lrodom-sim writes beside its captures as lrodomd.yaml): what the replay needs to
// decode the captures, and the sensors' extrinsics in the body (IMU) frame.
//
// Keys read (others under `sensors:` are errors, so a misspelt key does not pass silently;
// other top-level sections are left to their own readers):
//   lidar: model (vlp16 | puck_hires | hdl32e | vlp32c), return_mode, source_address, data_port,
//          position_port, rpm, cut_azimuth_deg, extrinsic {translation, rotation_wxyz}
//   can: [{interface, bit_rate}]
//   radar: type (smartmicro), interface, layout (v5), base_id, cycle_rate_hz, latency_ms,
//          extrinsic
//   imu: type (xsens-mti), interface, rate_hz, sends_sample_time, ids {...}, latency_ms,
//        extrinsic (must be the identity: the odometry's body frame is the IMU's)

#include <Eigen/Geometry>
#include <string>

#include "tools/bench/sensor_replay.hpp"
#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::bench {

struct SensorSetup {
  ReplayConfig replay;
  Eigen::Isometry3d body_from_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d body_from_radar = Eigen::Isometry3d::Identity();
};

// Throws std::runtime_error naming the file, the key and what is wrong.
SensorSetup load_sensor_setup(const std::string& path);

// The same for a simulated run, straight from its scenario.
SensorSetup sensor_setup_of(const sim::Scenario& scenario);

}  // namespace lrodom::bench
