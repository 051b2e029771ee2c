#pragma once
// The radar's ego-velocity as a measurement of the filter's state:
//   v_radar = R_br^T (R^T v + (w - b_g) x l_br),
// the body's velocity in the body frame plus the lever arm's rotation, seen in the radar frame
// (R_br: body_from_radar rotation, l_br: the radar's origin in the body frame, w: the gyro's
// raw rate). Jacobians for right rotation errors (R Exp(dtheta)):
//   d/d theta = R_br^T [R^T v]x,  d/d v = R_br^T R^T,  d/d b_g = R_br^T [l_br]x.

#include <Eigen/Core>

#include "core/lio/lio_state.hpp"

namespace lrodom::core {

struct RadarVelocityPrediction {
  Eigen::Vector3d velocity;                      // radar frame
  Eigen::Matrix<double, 3, kErrorDim> jacobian;  // against the error state
};

RadarVelocityPrediction predict_radar_velocity(const NavState& x, const Eigen::Vector3d& gyro,
                                               const Eigen::Matrix3d& body_from_radar_rotation,
                                               const Eigen::Vector3d& radar_lever_arm) noexcept;

}  // namespace lrodom::core
