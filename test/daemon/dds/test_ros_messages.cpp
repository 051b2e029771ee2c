// lrodom's outputs as ROS 2 messages, against hand-computed cases: the stamp split into
// (sec, nanosec), the pose and its covariance in odom (the filter's body-frame rotation block
// rotated by the orientation), the twist in base_link as the filter gives it, and the way back.

#include <gtest/gtest.h>

#include <cmath>

#include "daemon/dds/ros_messages.hpp"

namespace lrodom::daemon {
namespace {

TEST(RosMessages, StampsSplitIntoSecondsAndNanosecondsAndBack) {
  const RosTime t = ros_time(1'780'300'802'100'135'846);
  EXPECT_EQ(t.sec_, 1'780'300'802);
  EXPECT_EQ(t.nanosec_, 100'135'846u);
  EXPECT_EQ(time_ns(t), 1'780'300'802'100'135'846);
  // Before the epoch nanosec stays in 0..999999999, as ROS requires.
  const RosTime before = ros_time(-1);
  EXPECT_EQ(before.sec_, -1);
  EXPECT_EQ(before.nanosec_, 999'999'999u);
  EXPECT_EQ(time_ns(before), -1);
}

core::LioOutput yawed_output() {
  core::LioOutput out;
  out.valid = true;
  out.time_ns = 5'000'000'007;
  out.position = {1.0, 2.0, 3.0};
  // 90 degrees about z: the body's x axis points along odom's y.
  out.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  out.pose_covariance.diagonal() << 0.1, 0.2, 0.3, 0.01, 0.02, 0.03;
  out.pose_covariance(0, 3) = out.pose_covariance(3, 0) = 0.004;  // x with rotation about body x
  out.body_velocity = {4.0, 0.5, 0.0};
  out.body_angular_rate = {0.0, 0.0, 0.25};
  out.twist_covariance.diagonal() << 1e-4, 2e-4, 3e-4, 1e-6, 2e-6, 3e-6;
  return out;
}

TEST(RosMessages, PoseCovarianceIsInOdomAndTwistInBaseLink) {
  nav_msgs_msg_dds__Odometry_ m{};
  fill_odometry(yawed_output(), m);
  EXPECT_EQ(m.header_.stamp_.sec_, 5);
  EXPECT_EQ(m.header_.stamp_.nanosec_, 7u);
  EXPECT_DOUBLE_EQ(m.pose_.pose_.position_.y_, 2.0);
  EXPECT_NEAR(m.pose_.pose_.orientation_.z_, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(m.pose_.pose_.orientation_.w_, std::sqrt(0.5), 1e-15);
  const auto cov = [&](int r, int c) { return m.pose_.covariance_[r * 6 + c]; };
  // Position: already in odom.
  EXPECT_DOUBLE_EQ(cov(0, 0), 0.1);
  EXPECT_DOUBLE_EQ(cov(1, 1), 0.2);
  EXPECT_DOUBLE_EQ(cov(2, 2), 0.3);
  // A rotation about body x is one about odom y, and body y is odom -x: the variances swap.
  EXPECT_NEAR(cov(3, 3), 0.02, 1e-15);
  EXPECT_NEAR(cov(4, 4), 0.01, 1e-15);
  EXPECT_NEAR(cov(5, 5), 0.03, 1e-15);
  EXPECT_NEAR(cov(3, 4), 0.0, 1e-15);
  // The cross term follows its rotation axis: x with rotation about odom y, both orders.
  EXPECT_NEAR(cov(0, 4), 0.004, 1e-15);
  EXPECT_NEAR(cov(4, 0), 0.004, 1e-15);
  EXPECT_NEAR(cov(0, 3), 0.0, 1e-15);
  // The twist is in the body frame, as the filter gives it.
  EXPECT_DOUBLE_EQ(m.twist_.twist_.linear_.x_, 4.0);
  EXPECT_DOUBLE_EQ(m.twist_.twist_.linear_.y_, 0.5);
  EXPECT_DOUBLE_EQ(m.twist_.twist_.angular_.z_, 0.25);
  EXPECT_DOUBLE_EQ(m.twist_.covariance_[0], 1e-4);
  EXPECT_DOUBLE_EQ(m.twist_.covariance_[5 * 6 + 5], 3e-6);
  EXPECT_DOUBLE_EQ(m.twist_.covariance_[1], 0.0);
}

TEST(RosMessages, TransformIsTheBodysPoseInOdomAndPosesReadBack) {
  const core::LioOutput out = yawed_output();
  geometry_msgs_msg_dds__TransformStamped_ t{};
  fill_transform(out, t);
  EXPECT_DOUBLE_EQ(t.transform_.translation_.z_, 3.0);
  EXPECT_NEAR(t.transform_.rotation_.z_, std::sqrt(0.5), 1e-15);

  nav_msgs_msg_dds__Odometry_ m{};
  fill_odometry(out, m);
  for (const eval::StampedPose& p : {pose_of(m), pose_of(t)}) {
    EXPECT_EQ(p.time_ns, out.time_ns);
    EXPECT_EQ(p.position, out.position);
    EXPECT_EQ(p.orientation.coeffs(), out.orientation.coeffs());
  }
}

}  // namespace
}  // namespace lrodom::daemon
