#pragma once
// The radar's ego-velocity as a measurement of the filter's state:
//   v_radar = R_br^T (R^T v + (w - b_g) x l_br),
// the body's velocity in the body frame plus the lever arm's rotation, seen in the radar frame
// (R_br: body_from_radar rotation, l_br: the radar's origin in the body frame, w: the gyro's
// raw rate). Jacobians for right rotation errors (R Exp(dtheta)):
//   d/d theta = R_br^T [R^T v]x,  d/d v = R_br^T R^T,  d/d b_g = R_br^T [l_br]x.
//
// A cycle measured before the state's time (it came after the scan that moved the state on)
// is a measurement of the state at its own time, reached back to through the IMU's motion since
// then: with dR the body's rotation from the measurement's time t to the state's (R = R_t dR),
// dv the specific force integrated over it in the body frame at t (v = v_t + g dt + R_t dv),
//   R_t^T v_t = dR u - dv,  u = R^T (v - g dt),
// so d/d theta = R_br^T dR [u]x, d/d v = R_br^T dR R^T, d/d g = -dt R_br^T dR R^T. The motion's
// own dependence on the biases is left out: over the few tens of milliseconds a cycle is late
// it is far below the Doppler's noise.

#include <Eigen/Core>

#include "core/lio/lio_state.hpp"

namespace lrodom::core {

struct RadarVelocityPrediction {
  Eigen::Vector3d velocity;                      // radar frame
  Eigen::Matrix<double, 3, kErrorDim> jacobian;  // against the error state
};

// The IMU's motion from a measurement's time to the state's (none: the identity).
struct ImuMotionSince {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // dR: body at t -> body now
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // dv, body frame at t
  double dt = 0.0;                                         // s
};

// gyro: the raw rate at the measurement's time.
RadarVelocityPrediction predict_radar_velocity(const NavState& x, const Eigen::Vector3d& gyro,
                                               const Eigen::Matrix3d& body_from_radar_rotation,
                                               const Eigen::Vector3d& radar_lever_arm,
                                               const ImuMotionSince& since = {}) noexcept;

}  // namespace lrodom::core
