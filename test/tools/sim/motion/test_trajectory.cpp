#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "test/tools/sim/motion/test_paths.hpp"
#include "tools/sim/motion/trajectory.hpp"

namespace lrodom::sim {
namespace {

constexpr TimeNs kSec = core::kNsPerSec;

TimeNs at_seconds(const Trajectory& traj, double s) {
  return traj.start_ns() + std::llround(s * 1e9);
}

TEST(Trajectory, StraightCruiseHasNoRotationAndNoAcceleration) {
  const Trajectory traj(test::straight(0.0, 2.0));
  for (double t : {3.5, 10.0, 20.0}) {
    const BodyState s = traj.state(at_seconds(traj, t));
    EXPECT_NEAR((s.velocity - Eigen::Vector3d(2.0, 0.0, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.acceleration.norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.angular_velocity.norm(), 0.0, 1e-12);
    EXPECT_NEAR(s.orientation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
    // 1 s standing, a 2 s ramp covering v T / 2 = 2 m, then cruise.
    EXPECT_NEAR(s.position.x(), 2.0 + 2.0 * (t - 3.0), 1e-9);
  }
}

TEST(Trajectory, SpeedProfileStandsStillRampsSmoothlyAndArrives) {
  const Trajectory traj(test::straight(0.0, 2.0));
  // 50 m at 2 m/s: 1 s standing, 2 s ramp, (50 - 4) / 2 = 23 s cruise, 2 s ramp, 1 s standing.
  EXPECT_EQ(traj.end_ns() - traj.start_ns(), 29 * kSec);
  EXPECT_NEAR(traj.length_m(), 50.0, 1e-9);

  const BodyState before = traj.state(traj.start_ns() - kSec);
  const BodyState waiting = traj.state(at_seconds(traj, 0.5));
  for (const BodyState& s : {before, waiting}) {
    EXPECT_NEAR(s.position.norm(), 0.0, 1e-12);
    EXPECT_EQ(s.velocity.norm(), 0.0);
    EXPECT_EQ(s.acceleration.norm(), 0.0);
  }
  // Smoothstep ramp: peak acceleration 1.5 v / T at mid-ramp, half the speed there.
  const BodyState mid_ramp = traj.state(at_seconds(traj, 2.0));
  EXPECT_NEAR(mid_ramp.acceleration.x(), 1.5 * 2.0 / 2.0, 1e-12);
  EXPECT_NEAR(mid_ramp.velocity.x(), 1.0, 1e-12);
  // Acceleration is continuous at the ramp's ends (zero on both sides).
  EXPECT_NEAR(traj.state(at_seconds(traj, 1.0 + 1e-6)).acceleration.norm(), 0.0, 1e-5);
  EXPECT_NEAR(traj.state(at_seconds(traj, 3.0 - 1e-6)).acceleration.norm(), 0.0, 1e-5);
  const BodyState mid_stop = traj.state(at_seconds(traj, 27.0));
  EXPECT_NEAR(mid_stop.acceleration.x(), -1.5, 1e-12);

  const BodyState arrived = traj.state(traj.end_ns());
  const BodyState after = traj.state(traj.end_ns() + 10 * kSec);
  for (const BodyState& s : {arrived, after}) {
    EXPECT_NEAR(s.position.x(), 50.0, 1e-9);
    EXPECT_EQ(s.velocity.norm(), 0.0);
  }
}

TEST(Trajectory, PitchFollowsTheSlopeWithoutRoll) {
  const double slope = 0.1;
  const Trajectory traj(test::straight(slope, 1.0));
  const double alpha = std::atan(slope);
  const BodyState s = traj.state(at_seconds(traj, 10.0));
  const Eigen::Vector3d forward = s.orientation * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d left = s.orientation * Eigen::Vector3d::UnitY();
  EXPECT_NEAR((forward - Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha))).norm(), 0.0,
              1e-12);
  EXPECT_NEAR((left - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.velocity.z(), std::sin(alpha), 1e-12);
}

TEST(Trajectory, CircleGivesYawRateAndCentripetalAcceleration) {
  const double r = 10.0;
  const double v = 1.5;
  const Trajectory traj(test::circle(r, v));
  // The middle of the 1.5 turns, far from the spline's free ends and from the ramps. A cubic
  // spline with 5 degree knots follows the circle to about h^4 / r^3 ~ 1e-4 relative.
  for (double t : {25.0, 30.0, 35.0}) {
    const BodyState s = traj.state(at_seconds(traj, t));
    const Eigen::Vector3d centre(0.0, r, 0.0);
    EXPECT_NEAR((s.position - centre).norm(), r, 1e-4);
    EXPECT_NEAR(s.velocity.norm(), v, 1e-12);
    EXPECT_NEAR(s.angular_velocity.z(), v / r, 1e-3 * v / r);
    EXPECT_NEAR(s.angular_velocity.head<2>().norm(), 0.0, 1e-12);
    // Centripetal: v^2 / r towards the centre, i.e. along body +y.
    EXPECT_NEAR((s.acceleration - v * v / r * (centre - s.position) / r).norm(), 0.0,
                1e-3 * v * v / r);
    const Eigen::Vector3d forward = s.orientation * Eigen::Vector3d::UnitX();
    EXPECT_NEAR((forward - s.velocity / v).norm(), 0.0, 1e-12);
  }
}

TEST(Trajectory, FiniteDifferencesMatchAnalyticDerivatives) {
  const Trajectory traj(test::winding());
  // h = 10 us: truncation ~ h^2 and rounding ~ 1e-16 * 70 m / h both far below the bounds; the
  // acceleration bound also covers a kink in jerk (knots, ramp ends) of ~3 m/s^3 * h.
  const TimeNs h = 10'000;
  const double h_s = core::to_seconds(h);
  for (TimeNs t = traj.start_ns(); t <= traj.end_ns(); t += kSec / 4) {
    const BodyState prev = traj.state(t - h);
    const BodyState s = traj.state(t);
    const BodyState next = traj.state(t + h);
    EXPECT_NEAR(((next.position - prev.position) / (2 * h_s) - s.velocity).norm(), 0.0, 1e-7)
        << "t " << core::to_seconds(t - traj.start_ns());
    EXPECT_NEAR(((next.velocity - prev.velocity) / (2 * h_s) - s.acceleration).norm(), 0.0, 1e-4)
        << "t " << core::to_seconds(t - traj.start_ns());
    const Eigen::AngleAxisd delta(prev.orientation.conjugate() * next.orientation);
    EXPECT_NEAR((delta.axis() * delta.angle() / (2 * h_s) - s.angular_velocity).norm(), 0.0, 1e-7)
        << "t " << core::to_seconds(t - traj.start_ns());
    // Heading stays on the path: forward is the direction of travel whenever moving.
    if (s.velocity.norm() > 1e-3) {
      EXPECT_NEAR((s.orientation * Eigen::Vector3d::UnitX() - s.velocity.normalized()).norm(), 0.0,
                  1e-9);
    }
  }
}

TEST(Trajectory, PassesThroughTheWaypoints) {
  const TrajectoryConfig config = test::winding();
  const Path path(config.waypoints);
  // The spline interpolates: sweep s finely and find each waypoint on the curve.
  for (const Eigen::Vector3d& w : config.waypoints) {
    double best = 1e9;
    for (double s = 0.0; s <= path.length(); s += 1e-3) {
      best = std::min(best, (path.at(s).position - w).norm());
    }
    EXPECT_LT(best, 1e-3);
  }
}

TEST(Trajectory, RejectsBadConfigs) {
  TrajectoryConfig one = test::straight(0.0, 1.0);
  one.waypoints.resize(1);
  EXPECT_THROW(Trajectory{one}, std::invalid_argument);
  TrajectoryConfig repeated = test::straight(0.0, 1.0);
  repeated.waypoints.push_back(repeated.waypoints.back());
  EXPECT_THROW(Trajectory{repeated}, std::invalid_argument);
  // 50 m cannot hold two 2 s ramps at 30 m/s (60 m).
  EXPECT_THROW(Trajectory{test::straight(0.0, 30.0)}, std::invalid_argument);
  TrajectoryConfig no_speed = test::straight(0.0, 0.0);
  EXPECT_THROW(Trajectory{no_speed}, std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::sim
