#include "core/lio/radar_velocity_model.hpp"

namespace lrodom::core {

RadarVelocityPrediction predict_radar_velocity(const NavState& x, const Eigen::Vector3d& gyro,
                                               const Eigen::Matrix3d& body_from_radar_rotation,
                                               const Eigen::Vector3d& radar_lever_arm,
                                               const ImuMotionSince& since) noexcept {
  const Eigen::Matrix3d rt = body_from_radar_rotation.transpose();
  const Eigen::Vector3d u = x.rotation.transpose() * (x.velocity - since.dt * x.gravity);
  const Eigen::Vector3d v_body = since.rotation * u - since.velocity;  // at the measurement
  const Eigen::Vector3d omega = gyro - x.gyro_bias;
  const Eigen::Matrix3d to_radar = rt * since.rotation;
  RadarVelocityPrediction out;
  out.velocity = rt * (v_body + omega.cross(radar_lever_arm));
  out.jacobian.setZero();
  out.jacobian.block<3, 3>(0, kErrRotation) = to_radar * skew(u);
  out.jacobian.block<3, 3>(0, kErrVelocity) = to_radar * x.rotation.transpose();
  out.jacobian.block<3, 3>(0, kErrGyroBias) = rt * skew(radar_lever_arm);
  out.jacobian.block<3, 3>(0, kErrGravity) = -since.dt * to_radar * x.rotation.transpose();
  return out;
}

}  // namespace lrodom::core
