#pragma once
// The odometry's state on its manifold and the error state the filter works in.
//
// Nominal state: the body's (IMU's) position, rotation and velocity in the world frame, the
// gyro and accelerometer biases, and gravity in the world frame. The world frame is the body
// frame at initialisation, levelled: z up, yaw as the body's.
//
// Error state (18 dimensions): delta position, delta rotation, delta velocity, delta biases
// and delta gravity, each 3. Rotation errors are on the right, R = R_nominal Exp(delta theta):
// the body-frame perturbation, whose Jacobians for body-frame measurements (LiDAR points, the
// gyro) are the simple ones.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace lrodom::core {

inline constexpr int kErrorDim = 18;
// Offsets of each block in the error state.
inline constexpr int kErrPosition = 0;
inline constexpr int kErrRotation = 3;
inline constexpr int kErrVelocity = 6;
inline constexpr int kErrGyroBias = 9;
inline constexpr int kErrAccelBias = 12;
inline constexpr int kErrGravity = 15;

using ErrorVector = Eigen::Matrix<double, kErrorDim, 1>;
using ErrorCovariance = Eigen::Matrix<double, kErrorDim, kErrorDim>;

struct NavState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      // world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // world_from_body
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      // world
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();     // rad/s, body
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();    // m/s^2, body
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};                // m/s^2, world

  bool finite() const noexcept {
    return position.allFinite() && rotation.allFinite() && velocity.allFinite() &&
           gyro_bias.allFinite() && accel_bias.allFinite() && gravity.allFinite();
  }
};

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// Exp and Log of SO(3). Small angles use the first-order series, where the closed forms lose
// precision to 0/0.
inline Eigen::Matrix3d so3_exp(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-10) return Eigen::Matrix3d::Identity() + skew(w);
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

inline Eigen::Vector3d so3_log(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// x [+] dx.
inline NavState boxplus(const NavState& x, const ErrorVector& dx) {
  NavState y = x;
  y.position += dx.segment<3>(kErrPosition);
  y.rotation = x.rotation * so3_exp(dx.segment<3>(kErrRotation));
  y.velocity += dx.segment<3>(kErrVelocity);
  y.gyro_bias += dx.segment<3>(kErrGyroBias);
  y.accel_bias += dx.segment<3>(kErrAccelBias);
  y.gravity += dx.segment<3>(kErrGravity);
  return y;
}

// a [-] b: the error that takes b to a.
inline ErrorVector boxminus(const NavState& a, const NavState& b) {
  ErrorVector d;
  d.segment<3>(kErrPosition) = a.position - b.position;
  d.segment<3>(kErrRotation) = so3_log(b.rotation.transpose() * a.rotation);
  d.segment<3>(kErrVelocity) = a.velocity - b.velocity;
  d.segment<3>(kErrGyroBias) = a.gyro_bias - b.gyro_bias;
  d.segment<3>(kErrAccelBias) = a.accel_bias - b.accel_bias;
  d.segment<3>(kErrGravity) = a.gravity - b.gravity;
  return d;
}

}  // namespace lrodom::core
