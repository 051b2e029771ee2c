// body_motion_between against the closed-form arc of a constant yaw rate and forward speed.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/fusion/body_motion.hpp"

namespace {

using namespace lrodom::core;

std::vector<ImuSample> yawing(double rate, TimeNs from, TimeNs to, TimeNs step) {
  std::vector<ImuSample> v;
  for (TimeNs t = from; t <= to; t += step) {
    ImuSample s;
    s.time_ns = t;
    s.gyro_radps = {0.0, 0.0, rate};
    v.push_back(s);
  }
  return v;
}

// Pose after time T of a body turning at w with forward speed v, in its starting frame.
Eigen::Isometry3d arc(double w, double v, double t) {
  const double th = w * t;
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  a.linear() = Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  a.translation() = Eigen::Vector3d{v / w * std::sin(th), v / w * (1.0 - std::cos(th)), 0.0};
  return a;
}

void expect_near(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol) {
  EXPECT_LE((a.linear() - b.linear()).norm(), tol) << a.matrix() << "\n vs \n" << b.matrix();
  EXPECT_LE((a.translation() - b.translation()).norm(), tol)
      << a.translation().transpose() << " vs " << b.translation().transpose();
}

TEST(BodyMotion, ConstantYawRateAndSpeedIsAnArc) {
  const double w = 0.8;                                   // rad/s
  const double v = 12.0;                                  // m/s
  const auto imu = yawing(w, 0, 500'000'000, 2'500'000);  // 400 Hz
  const TimeNs from = 13'000'000;
  const TimeNs to = 113'300'000;  // 100.3 ms, ends between samples
  const Eigen::Isometry3d m = body_motion_between(imu, from, to, Eigen::Vector3d{v, 0.0, 0.0});
  // m maps points at `from` into the body frame at `to`: the inverse of the pose at `to`.
  expect_near(m, arc(w, v, 1e-9 * static_cast<double>(to - from)).inverse(), 1e-9);

  // A world point 20 m ahead at `from`, seen from the body at `to`.
  const Eigen::Vector3d p_to = m * Eigen::Vector3d{20.0, 0.0, 0.0};
  const double th = w * 0.1003;
  const Eigen::Vector3d c{v / w * std::sin(th), v / w * (1.0 - std::cos(th)), 0.0};
  const Eigen::Vector3d expect =
      Eigen::AngleAxisd(-th, Eigen::Vector3d::UnitZ()) * (Eigen::Vector3d{20.0, 0.0, 0.0} - c);
  EXPECT_LT((p_to - expect).norm(), 1e-9);
}

TEST(BodyMotion, BackwardsIsTheInverse) {
  const auto imu = yawing(-0.5, 0, 300'000'000, 5'000'000);
  const Eigen::Vector3d vel{6.0, 0.0, 0.0};
  const Eigen::Isometry3d fwd = body_motion_between(imu, 50'000'000, 120'000'000, vel);
  const Eigen::Isometry3d back = body_motion_between(imu, 120'000'000, 50'000'000, vel);
  expect_near(back, fwd.inverse(), 1e-12);
  expect_near(back, arc(-0.5, 6.0, 0.07), 1e-9);
  expect_near(body_motion_between(imu, 7, 7, vel), Eigen::Isometry3d::Identity(), 0.0);
}

TEST(BodyMotion, RateIsHeldOutsideTheSamples) {
  // Samples only inside [40, 60] ms; the interval is [0, 100] ms.
  const auto imu = yawing(0.3, 40'000'000, 60'000'000, 10'000'000);
  const Eigen::Isometry3d m =
      body_motion_between(imu, 0, 100'000'000, Eigen::Vector3d{5.0, 0.0, 0.0});
  expect_near(m, arc(0.3, 5.0, 0.1).inverse(), 1e-9);
}

TEST(BodyMotion, RateRampIsIntegratedExactly) {
  // Yaw rate linear in time, from 0 to 1 rad/s over 100 ms at 10 ms samples: yaw = t^2 / 0.2 / 2.
  std::vector<ImuSample> imu;
  for (int k = 0; k <= 10; ++k) {
    ImuSample s;
    s.time_ns = k * 10'000'000;
    s.gyro_radps = {0.0, 0.0, 0.1 * k};
    imu.push_back(s);
  }
  const Eigen::Isometry3d m = body_motion_between(imu, 0, 100'000'000, Eigen::Vector3d::Zero());
  const double yaw = std::atan2(m.linear()(1, 0), m.linear()(0, 0));
  EXPECT_NEAR(yaw, -0.05, 1e-12);  // -(integral of the rate) = -(1 * 0.1 / 2)
  EXPECT_NEAR(angular_rate_at(imu, 35'000'000).z(), 0.35, 1e-12);
}

TEST(BodyMotion, WithoutImuTheRotationIsIdentity) {
  const Eigen::Isometry3d m =
      body_motion_between({}, 0, 50'000'000, Eigen::Vector3d{10.0, 1.0, 0.0});
  EXPECT_TRUE(m.linear().isIdentity(0.0));
  EXPECT_LT((m.translation() - Eigen::Vector3d{-0.5, -0.05, 0.0}).norm(), 1e-12);
}

TEST(BodyMotion, BodyVelocityFromRadarRemovesTheLeverArm) {
  // Radar 3 m ahead of the body, yawed 90 deg left; the body drives at 10 m/s turning at
  // 0.5 rad/s: at the radar the velocity is (10, 1.5, 0) in the body frame, which the radar,
  // looking left, sees as (1.5, -10, 0).
  Eigen::Isometry3d br = Eigen::Isometry3d::Identity();
  br.translation() = Eigen::Vector3d{3.0, 0.0, 0.0};
  br.linear() =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d v = body_velocity_from_radar(Eigen::Vector3d{1.5, -10.0, 0.0}, br,
                                                     Eigen::Vector3d{0.0, 0.0, 0.5});
  EXPECT_LT((v - Eigen::Vector3d{10.0, 0.0, 0.0}).norm(), 1e-12);
}

}  // namespace
