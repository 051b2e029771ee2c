#pragma once
// An IMU sample's rate and specific force as vectors, for the filter's Eigen arithmetic.

#include <Eigen/Core>

#include "core/common/imu_sample.hpp"

namespace lrodom::core {

inline Eigen::Vector3d gyro_of(const ImuSample& s) {
  return {s.gyro_radps[0], s.gyro_radps[1], s.gyro_radps[2]};
}

inline Eigen::Vector3d accel_of(const ImuSample& s) {
  return {s.accel_mps2[0], s.accel_mps2[1], s.accel_mps2[2]};
}

}  // namespace lrodom::core
