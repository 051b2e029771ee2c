// The filter's start from hand-made IMU streams: a tilted vehicle at rest, one that moves from
// the start (with the radar's velocity), and streams that must not initialise.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/lio/imu_initializer.hpp"

namespace {

using namespace lrodom::core;

ImuSample sample(std::int64_t t, const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel) {
  ImuSample s;
  s.time_ns = t;
  s.gyro_radps = {gyro.x(), gyro.y(), gyro.z()};
  s.accel_mps2 = {accel.x(), accel.y(), accel.z()};
  return s;
}

TEST(ImuInitializer, StillWindowGivesTiltGravityAndGyroBias) {
  // Pitched 0.1 rad nose up, rolled 0.05 rad: the specific force at rest is R^T (0, 0, g).
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d f = r.transpose() * Eigen::Vector3d{0.0, 0.0, 9.80};
  const Eigen::Vector3d bias{0.002, -0.001, 0.003};
  std::vector<ImuSample> s;
  for (int k = 0; k <= 200; ++k) s.push_back(sample(k * 5'000'000LL, bias, f));
  const auto init = initialize_from_imu(s, {}, ImuInitializerConfig{});
  ASSERT_TRUE(init.has_value());
  EXPECT_FALSE(init->moving);
  EXPECT_LT((init->state.gyro_bias - bias).norm(), 1e-12);
  EXPECT_NEAR(init->state.gravity.z(), -9.80, 1e-9);
  // Levelled: the body's specific force maps onto the world's up.
  EXPECT_LT((init->state.rotation * f - Eigen::Vector3d{0.0, 0.0, 9.80}).norm(), 1e-9);
  // Not enough time yet, or a vehicle turning: nothing.
  EXPECT_FALSE(initialize_from_imu(std::span(s).first(150), {}, ImuInitializerConfig{}));
  std::vector<ImuSample> turning = s;
  for (std::size_t k = 0; k < turning.size(); k += 2) turning[k].gyro_radps[2] += 0.3;
  EXPECT_FALSE(initialize_from_imu(turning, {}, ImuInitializerConfig{}));
}

TEST(ImuInitializer, MovingStartUsesTheRadarVelocity) {
  // Level, accelerating forward at 0.5 m/s^2 from 1 m/s while yawing at 0.1 rad/s: in the body
  // frame v = (vx, 0, 0), dv/dt along x = 0.5 and the turn adds w x v = (0, 0.1 vx, 0); the
  // specific force is (0.5, 0.1 vx, 9.81) and rolls along with vx.
  std::vector<ImuSample> s;
  std::vector<BodyVelocitySample> v;
  for (int k = 0; k <= 500; ++k) {
    const double t = 0.005 * k;
    const double vx = 1.0 + 0.5 * t;
    s.push_back(sample(k * 5'000'000LL, {0.0, 0.0, 0.1}, {0.5, 0.1 * vx, 9.81}));
    if (k % 10 == 0) v.push_back({k * 5'000'000LL, {vx, 0.0, 0.0}});
  }
  const auto init = initialize_from_imu(s, v, ImuInitializerConfig{});
  ASSERT_TRUE(init.has_value());
  EXPECT_TRUE(init->moving);
  // Level to the window's averaging (the centripetal term uses the window's mean velocity).
  const Eigen::Vector3d up = init->state.rotation.transpose() * Eigen::Vector3d::UnitZ();
  EXPECT_LT(std::acos(std::min(1.0, up.z())), 2e-3);
  EXPECT_NEAR(init->state.gravity.z(), -9.81, 0.02);
  EXPECT_NEAR(init->state.velocity.norm(), 2.25, 1e-9);
  // Without radar velocities a moving vehicle does not initialise.
  EXPECT_FALSE(initialize_from_imu(s, {}, ImuInitializerConfig{}));
}

}  // namespace
