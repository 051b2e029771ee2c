#include "core/lio/radar_velocity_model.hpp"

namespace lrodom::core {

RadarVelocityPrediction predict_radar_velocity(const NavState& x, const Eigen::Vector3d& gyro,
                                               const Eigen::Matrix3d& body_from_radar_rotation,
                                               const Eigen::Vector3d& radar_lever_arm) noexcept {
  const Eigen::Matrix3d rt = body_from_radar_rotation.transpose();
  const Eigen::Vector3d v_body = x.rotation.transpose() * x.velocity;
  const Eigen::Vector3d omega = gyro - x.gyro_bias;
  RadarVelocityPrediction out;
  out.velocity = rt * (v_body + omega.cross(radar_lever_arm));
  out.jacobian.setZero();
  out.jacobian.block<3, 3>(0, kErrRotation) = rt * skew(v_body);
  out.jacobian.block<3, 3>(0, kErrVelocity) = rt * x.rotation.transpose();
  out.jacobian.block<3, 3>(0, kErrGyroBias) = rt * skew(radar_lever_arm);
  return out;
}

}  // namespace lrodom::core
