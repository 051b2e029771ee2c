#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "tools/sim/scene/moving_object.hpp"

namespace lrodom::sim {
namespace {

constexpr TimeNs kSec = core::kNsPerSec;

// A pedestrian walking along x from the origin to x = 10 m at 1.25 m/s: every expected value
// below follows from s = 1.25 t by hand.
MovingObjectConfig straight_walker() {
  MovingObjectConfig c;
  c.waypoints = {{0.0, 0.0, 0.0}, {10.0, 0.0, 0.0}};
  c.speed_mps = 1.25;
  c.size = kPedestrianSize;
  return c;
}

TEST(MovingObject, BoxAndVelocityAlongAStraightPath) {
  const MovingObject walker(straight_walker());
  const ObjectState s = walker.state(2 * kSec);  // 2.5 m along
  EXPECT_NEAR(s.box.center.x(), 2.5f, 1e-5f);
  EXPECT_NEAR(s.box.center.y(), 0.0f, 1e-5f);
  EXPECT_NEAR(s.box.center.z(), 0.85f, 1e-6f);  // stands on the path: half of 1.7 m up
  EXPECT_NEAR(s.box.half_size.x(), 0.25f, 1e-6f);
  EXPECT_NEAR(s.box.half_size.y(), 0.25f, 1e-6f);
  EXPECT_NEAR(s.box.half_size.z(), 0.85f, 1e-6f);
  EXPECT_NEAR(s.yaw, 0.0f, 1e-6f);
  EXPECT_NEAR(s.velocity.x(), 1.25f, 1e-5f);
  EXPECT_NEAR(s.velocity.y(), 0.0f, 1e-6f);
  EXPECT_NEAR(s.velocity.z(), 0.0f, 1e-6f);
  EXPECT_NEAR(s.yaw_rate, 0.0f, 1e-6f);

  const ObjectState later = walker.state(6 * kSec);  // 7.5 m along
  EXPECT_NEAR(later.box.center.x(), 7.5f, 1e-5f);
}

TEST(MovingObject, TurnsBackAtThePathEnd) {
  const MovingObject walker(straight_walker());
  // 12.5 m of route on a 10 m path: 2.5 m back from the end, facing -x.
  const ObjectState back = walker.state(10 * kSec);
  EXPECT_NEAR(back.box.center.x(), 7.5f, 1e-5f);
  EXPECT_NEAR(back.velocity.x(), -1.25f, 1e-5f);
  EXPECT_NEAR(back.box.cos_yaw, -1.0f, 1e-6f);
  EXPECT_NEAR(std::abs(back.yaw), std::numbers::pi_v<float>, 1e-6f);
  // 20 m of route: back at the start, walking out again.
  const ObjectState again = walker.state(16 * kSec + 400'000'000);  // 20.5 m
  EXPECT_NEAR(again.box.center.x(), 0.5f, 1e-5f);
  EXPECT_NEAR(again.velocity.x(), 1.25f, 1e-5f);
  // Before the reference time the motion runs backwards in time: -2.5 m of route is 2.5 m
  // from the start on the way back.
  const ObjectState before = walker.state(-2 * kSec);
  EXPECT_NEAR(before.box.center.x(), 2.5f, 1e-5f);
  EXPECT_NEAR(before.velocity.x(), -1.25f, 1e-5f);
}

TEST(MovingObject, HeadingFollowsADiagonalPath) {
  MovingObjectConfig c = straight_walker();
  c.waypoints = {{0.0, 0.0, 0.0}, {3.0, 4.0, 0.0}};  // a 3-4-5 triangle
  c.speed_mps = 1.0;
  const ObjectState s = MovingObject(c).state(1 * kSec);
  EXPECT_NEAR(s.box.center.x(), 0.6f, 1e-5f);
  EXPECT_NEAR(s.box.center.y(), 0.8f, 1e-5f);
  EXPECT_NEAR(s.yaw, std::atan2(4.0f, 3.0f), 1e-5f);
  EXPECT_NEAR(s.velocity.x(), 0.6f, 1e-5f);
  EXPECT_NEAR(s.velocity.y(), 0.8f, 1e-5f);
}

TEST(MovingObject, RayHitsTheBoxWhereItIsAtEachTime) {
  const MovingObject walker(straight_walker());
  const Ray ray{{-5.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 0.0f}};
  // At 2 s the box spans x in [2.25, 2.75]; at 6 s, [7.25, 7.75].
  const auto at2 = walker.intersect(ray, 100.0f, 2 * kSec);
  ASSERT_TRUE(at2);
  EXPECT_NEAR(at2->distance, 7.25f, 1e-4f);
  EXPECT_NEAR(at2->normal.x(), -1.0f, 1e-6f);
  const auto at6 = walker.intersect(ray, 100.0f, 6 * kSec);
  ASSERT_TRUE(at6);
  EXPECT_NEAR(at6->distance, 12.25f, 1e-4f);
  // Out of range at 6 s, and over the head (1.7 m) at any time.
  EXPECT_FALSE(walker.intersect(ray, 12.0f, 6 * kSec));
  const Ray high{{-5.0f, 0.0f, 1.8f}, {1.0f, 0.0f, 0.0f}};
  EXPECT_FALSE(walker.intersect(high, 100.0f, 2 * kSec));
  // A ray across the path at x = 2.5 m hits at 2 s, not at 6 s.
  const Ray across{{2.5f, -10.0f, 1.0f}, {0.0f, 1.0f, 0.0f}};
  const auto crossing = walker.intersect(across, 100.0f, 2 * kSec);
  ASSERT_TRUE(crossing);
  EXPECT_NEAR(crossing->distance, 9.75f, 1e-4f);
  EXPECT_FALSE(walker.intersect(across, 100.0f, 6 * kSec));
}

// A car going counter-clockwise round a circle of radius 20 m: yaw rate v / R, positive.
TEST(MovingObject, CarOnALoopTurnsAtSpeedOverRadius) {
  MovingObjectConfig c;
  c.kind = ObjectKind::kCar;
  c.size = kCarSize;
  c.mode = PathMode::kLoop;
  c.speed_mps = 5.0;
  const double radius = 20.0;
  for (int i = 0; i <= 36; ++i) {
    const double a = 2.0 * std::numbers::pi * (i % 36) / 36.0;
    c.waypoints.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
  }
  const MovingObject car(c);
  // Half way round, far from the loop's joint (where the natural spline flattens).
  const double half_loop_s = std::numbers::pi * radius / c.speed_mps;
  const ObjectState s = car.state(static_cast<TimeNs>(half_loop_s * 1e9));
  EXPECT_NEAR(s.box.center.x(), -20.0f, 0.05f);
  EXPECT_NEAR(s.box.center.y(), 0.0f, 0.2f);
  EXPECT_NEAR(s.yaw_rate, 5.0f / 20.0f, 0.01f);
  EXPECT_NEAR(std::abs(s.yaw), std::numbers::pi_v<float> / 2.0f, 0.02f);  // heading -y
  EXPECT_NEAR(s.velocity.norm(), 5.0f, 1e-3f);
  // One lap later it is in the same place.
  const TimeNs t = static_cast<TimeNs>(half_loop_s * 1e9);
  const TimeNs lap = static_cast<TimeNs>(car.path_length() / c.speed_mps * 1e9);
  const ObjectState next = car.state(t + lap);
  EXPECT_NEAR((next.box.center - s.box.center).norm(), 0.0f, 1e-3f);
}

TEST(MovingObject, PointVelocityAddsTheTurn) {
  ObjectState s;
  s.box = make_box({0.0f, 0.0f, 0.0f}, {4.0f, 2.0f, 1.0f}, 0.0f);
  s.velocity = {3.0f, 0.0f, 0.0f};
  s.yaw_rate = 0.5f;
  // omega x r with omega = 0.5 z and r = 2 x is 1 y.
  const Eigen::Vector3f v = s.point_velocity({2.0f, 0.0f, 0.0f});
  EXPECT_NEAR(v.x(), 3.0f, 1e-6f);
  EXPECT_NEAR(v.y(), 1.0f, 1e-6f);
  EXPECT_TRUE(s.contains({1.9f, 0.9f, 0.4f}));
  EXPECT_FALSE(s.contains({2.1f, 0.0f, 0.0f}));
  EXPECT_TRUE(s.contains({2.1f, 0.0f, 0.0f}, 0.2f));
}

TEST(MovingObject, RejectsBadConfigs) {
  MovingObjectConfig negative = straight_walker();
  negative.speed_mps = -1.0;
  EXPECT_THROW(MovingObject{negative}, std::invalid_argument);
  MovingObjectConfig flat = straight_walker();
  flat.size.z() = 0.0;
  EXPECT_THROW(MovingObject{flat}, std::invalid_argument);
  MovingObjectConfig open_loop = straight_walker();
  open_loop.mode = PathMode::kLoop;
  EXPECT_THROW(MovingObject{open_loop}, std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::sim
