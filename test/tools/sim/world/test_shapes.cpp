#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tools/sim/world/shapes.hpp"

namespace lrodom::sim {
namespace {

constexpr float kTol = 1e-5f;

Ray ray_from(float x, float y, float z, float dx, float dy, float dz) {
  return {Eigen::Vector3f(x, y, z), Eigen::Vector3f(dx, dy, dz).normalized()};
}

void expect_hit(const std::optional<SurfaceHit>& hit, float distance,
                const Eigen::Vector3f& normal) {
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance, distance, kTol);
  EXPECT_NEAR(hit->normal.x(), normal.x(), kTol);
  EXPECT_NEAR(hit->normal.y(), normal.y(), kTol);
  EXPECT_NEAR(hit->normal.z(), normal.z(), kTol);
}

// 2 x 2 x 2 m, centred 10 m ahead at 1 m height.
const OrientedBox kCube = make_box({10.0f, 0.0f, 1.0f}, {2.0f, 2.0f, 2.0f}, 0.0f);

TEST(OrientedBox, HitsTheNearFaceHeadOn) {
  expect_hit(intersect(kCube, ray_from(0, 0, 1, 1, 0, 0), 100.0f), 9.0f, -Eigen::Vector3f::UnitX());
  expect_hit(intersect(kCube, ray_from(10, 0, 7, 0, 0, -1), 100.0f), 5.0f,
             Eigen::Vector3f::UnitZ());
}

TEST(OrientedBox, HitsAtAnAngle) {
  // Aimed at the near face's point (9, 0.5, 1.5) from the origin at 1 m height.
  const Eigen::Vector3f target(9.0f, 0.5f, 1.5f);
  const Eigen::Vector3f origin(0.0f, 0.0f, 1.0f);
  const Ray ray{origin, (target - origin).normalized()};
  expect_hit(intersect(kCube, ray, 100.0f), (target - origin).norm(), -Eigen::Vector3f::UnitX());
}

TEST(OrientedBox, MissesBesideBehindAndBeyondRange) {
  EXPECT_FALSE(intersect(kCube, ray_from(0, 0, 2.5f, 1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(kCube, ray_from(0, 1.5f, 1, 1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(kCube, ray_from(0, 0, 1, -1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(kCube, ray_from(0, 0, 1, 1, 0, 0), 8.9f));
}

TEST(OrientedBox, GrazingTheTopFaceCounts) {
  // A ray lying in the plane of the top face touches the box along it.
  expect_hit(intersect(kCube, ray_from(0, 0, 2, 1, 0, 0), 100.0f), 9.0f, -Eigen::Vector3f::UnitX());
}

TEST(OrientedBox, RayStartingInsideHitsOnTheWayOut) {
  const auto hit = intersect(kCube, ray_from(10, 0, 1, 0, 1, 0), 100.0f);
  expect_hit(hit, 1.0f, Eigen::Vector3f::UnitY());
  EXPECT_GT(hit->normal.dot(Eigen::Vector3f::UnitY()), 0.0f);
}

TEST(OrientedBox, QuarterTurnSwapsLengthAndWidth) {
  // 4 m long and 2 m wide, turned to lie along y: 1 m half-extent in x, 2 m in y.
  const OrientedBox box = make_box({0, 0, 0}, {4, 2, 2}, std::numbers::pi_v<float> / 2.0f);
  expect_hit(intersect(box, ray_from(-10, 0, 0, 1, 0, 0), 100.0f), 9.0f, -Eigen::Vector3f::UnitX());
  expect_hit(intersect(box, ray_from(0, -10, 0, 0, 1, 0), 100.0f), 8.0f, -Eigen::Vector3f::UnitY());
  expect_hit(intersect(box, ray_from(-10, 1.5f, 0, 1, 0, 0), 100.0f), 9.0f,
             -Eigen::Vector3f::UnitX());
  EXPECT_FALSE(intersect(box, ray_from(-10, 2.5f, 0, 1, 0, 0), 100.0f));
}

TEST(OrientedBox, RotatedFaceNormalTurnsWithTheBox) {
  const float yaw = 30.0f * std::numbers::pi_v<float> / 180.0f;
  const Eigen::Vector3f axis(std::cos(yaw), std::sin(yaw), 0.0f);
  const Eigen::Vector3f center(3.0f, -2.0f, 1.0f);
  const OrientedBox box = make_box(center, {4, 2, 2}, yaw);
  // Along the box's own x axis, towards its end face 2 m from the centre.
  const Ray ray{center - 10.0f * axis, axis};
  expect_hit(intersect(box, ray, 100.0f), 8.0f, -axis);
  // Along its y axis, 1 m to the side face.
  const Eigen::Vector3f side(-std::sin(yaw), std::cos(yaw), 0.0f);
  expect_hit(intersect(box, Ray{center + 10.0f * side, -side}, 100.0f), 9.0f, side);
}

// A pole 0.5 m in radius and 3 m tall at x = 5.
const Cylinder kPole{{5.0f, 0.0f, 0.0f}, 0.5f, 3.0f};

TEST(Cylinder, HitsTheMantle) {
  expect_hit(intersect(kPole, ray_from(0, 0, 1, 1, 0, 0), 100.0f), 4.5f, -Eigen::Vector3f::UnitX());
  // Rising to meet the mantle at 1 m height.
  expect_hit(intersect(kPole, ray_from(0, 0, 0, 4.5f, 0, 1), 100.0f), std::hypot(4.5f, 1.0f),
             -Eigen::Vector3f::UnitX());
  expect_hit(intersect(kPole, ray_from(5, -10, 2, 0, 1, 0), 100.0f), 9.5f,
             -Eigen::Vector3f::UnitY());
}

TEST(Cylinder, HitsTheCaps) {
  expect_hit(intersect(kPole, ray_from(4.8f, 0, 5, 0, 0, -1), 100.0f), 2.0f,
             Eigen::Vector3f::UnitZ());
  expect_hit(intersect(kPole, ray_from(5, 0.2f, -2, 0, 0, 1), 100.0f), 2.0f,
             -Eigen::Vector3f::UnitZ());
  // Steeply down onto the top cap: from 1 m above it, 0.3 m short of the axis, at 45 degrees.
  expect_hit(intersect(kPole, ray_from(4.7f - 1.0f, 0, 4, 1, 0, -1), 100.0f), std::sqrt(2.0f),
             Eigen::Vector3f::UnitZ());
}

TEST(Cylinder, TangentRayTouches) {
  expect_hit(intersect(kPole, ray_from(0, 0.5f, 1, 1, 0, 0), 100.0f), 5.0f,
             Eigen::Vector3f::UnitY());
}

TEST(Cylinder, Misses) {
  EXPECT_FALSE(intersect(kPole, ray_from(0, 0.6f, 1, 1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(kPole, ray_from(0, 0, 3.5f, 1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(kPole, ray_from(5.6f, 0, 5, 0, 0, -1), 100.0f));
  EXPECT_FALSE(intersect(kPole, ray_from(0, 0, 1, -1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(kPole, ray_from(0, 0, 1, 1, 0, 0), 4.4f));
}

TEST(Cylinder, RayStartingInsideHitsOnTheWayOut) {
  expect_hit(intersect(kPole, ray_from(5, 0, 1, 1, 0, 0), 100.0f), 0.5f, Eigen::Vector3f::UnitX());
  expect_hit(intersect(kPole, ray_from(5, 0, 1, 0, 0, 1), 100.0f), 2.0f, Eigen::Vector3f::UnitZ());
}

// A tree crown: 2 m by 1 m by 3 m semi-axes, centred at 5 m height.
const Ellipsoid kCrown{{0.0f, 0.0f, 5.0f}, {2.0f, 1.0f, 3.0f}};

TEST(Ellipsoid, HitsAlongEachAxis) {
  expect_hit(intersect(kCrown, ray_from(-10, 0, 5, 1, 0, 0), 100.0f), 8.0f,
             -Eigen::Vector3f::UnitX());
  expect_hit(intersect(kCrown, ray_from(0, -10, 5, 0, 1, 0), 100.0f), 9.0f,
             -Eigen::Vector3f::UnitY());
  expect_hit(intersect(kCrown, ray_from(0, 0, 20, 0, 0, -1), 100.0f), 12.0f,
             Eigen::Vector3f::UnitZ());
}

TEST(Ellipsoid, NormalIsTheGradientNotTheRadius) {
  // At (sqrt 2, 1/sqrt 2) on the equator the gradient (x/4, y/1) points along (1, 2)/sqrt 5.
  const float y = 1.0f / std::sqrt(2.0f);
  const Eigen::Vector3f normal = Eigen::Vector3f(1.0f, 2.0f, 0.0f).normalized();
  expect_hit(intersect(kCrown, ray_from(std::sqrt(2.0f) + 5.0f, y, 5, -1, 0, 0), 100.0f), 5.0f,
             normal);
}

TEST(Ellipsoid, TangentTouchesAndOutsideMisses) {
  expect_hit(intersect(kCrown, ray_from(-10, 1, 5, 1, 0, 0), 100.0f), 10.0f,
             Eigen::Vector3f::UnitY());
  EXPECT_FALSE(intersect(kCrown, ray_from(-10, 1.01f, 5, 1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(kCrown, ray_from(-10, 0, 5, -1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(kCrown, ray_from(-10, 0, 5, 1, 0, 0), 7.9f));
}

TEST(Ellipsoid, RayStartingInsideHitsOnTheWayOut) {
  expect_hit(intersect(kCrown, ray_from(0, 0, 5, 1, 0, 0), 100.0f), 2.0f, Eigen::Vector3f::UnitX());
}

TEST(Bounds, CoverEachShape) {
  const Aabb box = bounds(make_box({0, 0, 1}, {4, 2, 2}, std::numbers::pi_v<float> / 4.0f));
  const float half = 3.0f / std::sqrt(2.0f);  // (2 + 1) / sqrt 2 for a 45 degree turn
  EXPECT_NEAR(box.upper.x(), half, kTol);
  EXPECT_NEAR(box.lower.y(), -half, kTol);
  EXPECT_NEAR(box.upper.z(), 2.0f, kTol);
  const Aabb pole = bounds(kPole);
  EXPECT_EQ(pole.lower, Eigen::Vector3f(4.5f, -0.5f, 0.0f));
  EXPECT_EQ(pole.upper, Eigen::Vector3f(5.5f, 0.5f, 3.0f));
  const Aabb crown = bounds(kCrown);
  EXPECT_EQ(crown.lower, Eigen::Vector3f(-2.0f, -1.0f, 2.0f));
  EXPECT_EQ(crown.upper, Eigen::Vector3f(2.0f, 1.0f, 8.0f));
}

}  // namespace
}  // namespace lrodom::sim
