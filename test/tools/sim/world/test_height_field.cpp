#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tools/sim/world/height_field.hpp"

namespace lrodom::sim {
namespace {

Ray ray_from(float x, float y, float z, float dx, float dy, float dz) {
  return {Eigen::Vector3f(x, y, z), Eigen::Vector3f(dx, dy, dz).normalized()};
}

void expect_normal(const SurfaceHit& hit, const Eigen::Vector3f& normal, float tol = 1e-5f) {
  EXPECT_NEAR(hit.normal.x(), normal.x(), tol);
  EXPECT_NEAR(hit.normal.y(), normal.y(), tol);
  EXPECT_NEAR(hit.normal.z(), normal.z(), tol);
}

TEST(HeightField, FlatPlane) {
  const HeightField flat{.base_height = 0.5f, .waves = {}};
  auto hit = intersect(flat, ray_from(0, 0, 2, 1, 0, -1), 100.0f);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 1.5f * std::sqrt(2.0f), 1e-5f);
  expect_normal(*hit, Eigen::Vector3f::UnitZ());
  EXPECT_FALSE(intersect(flat, ray_from(0, 0, 2, 1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(flat, ray_from(0, 0, 2, 1, 0, 1), 100.0f));
  EXPECT_FALSE(intersect(flat, ray_from(0, 0, 2, 1, 0, -1), 2.0f));
  // From below the ground the crossing is where the ray comes up through it.
  hit = intersect(flat, ray_from(0, 0, 0, 0, 0, 1), 100.0f);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 0.5f, 1e-6f);
  expect_normal(*hit, Eigen::Vector3f::UnitZ());
}

TEST(HeightField, KnownSlope) {
  // Rising 10 cm per metre forward.
  const HeightField slope{.slope_x = 0.1f, .waves = {}};
  const Eigen::Vector3f normal = Eigen::Vector3f(-0.1f, 0.0f, 1.0f).normalized();
  auto hit = intersect(slope, ray_from(0, 0, 2, 0, 0, -1), 100.0f);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 2.0f, 1e-6f);
  expect_normal(*hit, normal);
  // A level ray at 1 m meets the rising ground where h = 1, at x = 10.
  hit = intersect(slope, ray_from(0, 0, 1, 1, 0, 0), 100.0f);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 10.0f, 1e-5f);
  expect_normal(*hit, normal);
  // Level rays going downhill or along the contour lines never meet it.
  EXPECT_FALSE(intersect(slope, ray_from(0, 0, 1, -1, 0, 0), 100.0f));
  EXPECT_FALSE(intersect(slope, ray_from(5, 0, 1, 0, 1, 0), 100.0f));
}

const HeightField kRolling{
    .base_height = -0.2f,
    .slope_x = 0.02f,
    .slope_y = -0.01f,
    .waves = {{0.3f, 0.2f, 0.1f, 0.4f}, {0.1f, -0.05f, 0.3f, 1.0f}},
};

TEST(HeightField, WavesStraightDown) {
  const auto hit = intersect(kRolling, ray_from(3, 4, 5, 0, 0, -1), 100.0f);
  ASSERT_TRUE(hit);
  // By hand: -0.2 + 0.06 - 0.04 + 0.3 sin(1.4) + 0.1 sin(2.05).
  const float h = -0.18f + 0.3f * std::sin(1.4f) + 0.1f * std::sin(2.05f);
  EXPECT_NEAR(hit->distance, 5.0f - h, 1e-5f);
  expect_normal(*hit, kRolling.normal(3, 4));
  const Eigen::Vector3f n = kRolling.normal(3, 4);
  const float hx = 0.02f + 0.3f * 0.2f * std::cos(1.4f) - 0.1f * 0.05f * std::cos(2.05f);
  EXPECT_NEAR(n.x() / n.z(), -hx, 1e-5f);
}

TEST(HeightField, LevelRayAlongACrestLineNeverCrosses) {
  // A wave along x only; a level ray along y keeps the same height above the ground.
  const HeightField ridges{.waves = {{0.2f, 0.5f, 0.0f, 0.0f}}};
  const float x = 3.14159f;  // h = 0.2 sin(1.57) = 0.2
  EXPECT_FALSE(intersect(ridges, ray_from(x, 0, 0.3f, 0, 1, 0), 100.0f));
  EXPECT_FALSE(intersect(ridges, ray_from(x, 0, 0.1f, 0, 1, 0), 100.0f));
}

TEST(HeightField, WavyGroundFromBelowComesUpThroughIt) {
  const auto hit = intersect(kRolling, ray_from(3, 4, -2, 0, 0, 1), 100.0f);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->distance, 2.0f + kRolling.height(3, 4), 1e-5f);
  EXPECT_GT(hit->normal.z(), 0.0f);
}

TEST(HeightField, RandomRaysLandOnTheSurfaceAndCrossNothingEarlier) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> position(-50.0f, 50.0f);
  std::uniform_real_distribution<float> elevation(-0.5f, 0.05f);
  std::uniform_real_distribution<float> azimuth(-3.14159f, 3.14159f);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const float x = position(rng);
    const float y = position(rng);
    const float el = elevation(rng);
    const float az = azimuth(rng);
    const Ray ray{{x, y, kRolling.height(x, y) + 1.8f},
                  {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)}};
    const auto hit = intersect(kRolling, ray, 100.0f);
    if (!hit) continue;
    ++hits;
    const Eigen::Vector3f p = ray.origin + hit->distance * ray.direction;
    ASSERT_NEAR(p.z(), kRolling.height(p.x(), p.y()), 1e-3f);
    for (float t = 0.0f; t < hit->distance - 0.02f; t += 0.01f) {
      const Eigen::Vector3f q = ray.origin + t * ray.direction;
      ASSERT_GT(q.z(), kRolling.height(q.x(), q.y())) << "earlier crossing on ray " << i;
    }
  }
  EXPECT_GT(hits, 1500);
}

}  // namespace
}  // namespace lrodom::sim
