// PointGrid against brute force: the same nearest point (ties to the lowest index) and the same
// set of xy neighbours, on random clouds, for several cell sizes and bucket counts.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/common/lidar_point.hpp"
#include "core/fusion/point_grid.hpp"

namespace {

using lrodom::core::GridNeighbour;
using lrodom::core::GridPlane;
using lrodom::core::LidarPoint;
using lrodom::core::PointGrid;
using lrodom::core::PointGridConfig;

std::vector<LidarPoint> random_cloud(std::size_t n, float extent, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  std::vector<LidarPoint> pts(n);
  for (auto& p : pts) {
    p = LidarPoint{};
    p.x = u(rng);
    p.y = u(rng);
    p.z = 0.3f * u(rng);
  }
  return pts;
}

Eigen::Vector3f xyz(const LidarPoint& p) { return {p.x, p.y, p.z}; }

bool brute_nearest(const std::vector<LidarPoint>& pts, std::size_t n, const Eigen::Vector3f& q,
                   float radius, GridNeighbour& out) {
  float best = radius * radius;
  bool found = false;
  for (std::size_t i = 0; i < n; ++i) {
    const float d = (xyz(pts[i]) - q).squaredNorm();
    if (d < best) {  // strict, so the first (lowest index) of equals wins
      best = d;
      out = GridNeighbour{static_cast<std::uint32_t>(i), d};
      found = true;
    }
  }
  return found;
}

std::vector<std::uint32_t> brute_xy(const std::vector<LidarPoint>& pts, const Eigen::Vector2f& q,
                                    float radius) {
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2f d = Eigen::Vector2f{pts[i].x, pts[i].y} - q;
    if (d.squaredNorm() < radius * radius) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

struct GridCase {
  float cell;
  std::size_t buckets;
  float radius;
};

class PointGridBruteForce : public ::testing::TestWithParam<GridCase> {};

TEST_P(PointGridBruteForce, Nearest3dMatchesBruteForce) {
  const GridCase c = GetParam();
  const auto pts = random_cloud(5000, 20.0f, 7);
  PointGrid grid(PointGridConfig{8000, c.buckets, c.cell});
  const auto stats = grid.build(pts, GridPlane::kXyz);
  EXPECT_EQ(stats.indexed, 5000u);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-22.0f, 22.0f);
  int found = 0;
  for (int k = 0; k < 3000; ++k) {
    // Half the queries at a point's own position plus a small offset, half anywhere.
    Eigen::Vector3f q{u(rng), u(rng), 0.3f * u(rng)};
    if (k % 2 == 0) q = xyz(pts[static_cast<std::size_t>(k) % pts.size()]) + 0.05f * q;
    GridNeighbour g{}, b{};
    const bool gf = grid.nearest_within(q, c.radius, g);
    const bool bf = brute_nearest(pts, pts.size(), q, c.radius, b);
    ASSERT_EQ(gf, bf) << "query " << k;
    if (gf) {
      ++found;
      EXPECT_EQ(g.index, b.index);
      EXPECT_EQ(g.distance_sq, b.distance_sq);
    }
  }
  EXPECT_GT(found, 100);  // the test does exercise hits
}

TEST_P(PointGridBruteForce, NeighboursXyMatchBruteForce) {
  const GridCase c = GetParam();
  const auto pts = random_cloud(5000, 20.0f, 9);
  // Both planes answer 2-D queries: kXy with one cell per column, kXyz over its z cells.
  for (const GridPlane plane : {GridPlane::kXy, GridPlane::kXyz}) {
    PointGrid grid(PointGridConfig{8000, c.buckets, c.cell});
    grid.build(pts, plane);
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> u(-22.0f, 22.0f);
    std::size_t total = 0;
    for (int k = 0; k < 1000; ++k) {
      const Eigen::Vector2f q{u(rng), u(rng)};
      std::vector<std::uint32_t> got;
      grid.for_each_within_xy(q, c.radius, [&](std::uint32_t i, const Eigen::Vector2f& d) {
        got.push_back(i);
        EXPECT_EQ(d, Eigen::Vector2f(Eigen::Vector2f{pts[i].x, pts[i].y} - q));
      });
      std::sort(got.begin(), got.end());
      EXPECT_EQ(std::adjacent_find(got.begin(), got.end()), got.end()) << "a point twice";
      EXPECT_EQ(got, brute_xy(pts, q, c.radius)) << "query " << k;
      total += got.size();
    }
    EXPECT_GT(total, 500u);
  }
}

INSTANTIATE_TEST_SUITE_P(Cells, PointGridBruteForce,
                         ::testing::Values(GridCase{1.0f, 1u << 16, 1.0f},  // the default
                                           GridCase{0.4f, 1u << 12, 1.0f},  // small cells
                                           GridCase{2.5f, 1u << 16, 1.0f},  // large cells
                                           GridCase{1.0f, 1u, 1.0f},        // one bucket
                                           GridCase{1.0f, 64u, 0.3f}));     // collisions

TEST(PointGrid, EmptyScanAnswersNothing) {
  PointGrid grid(PointGridConfig{100, 256, 1.0f});
  const std::vector<LidarPoint> none;
  EXPECT_EQ(grid.build(none, GridPlane::kXyz).indexed, 0u);
  GridNeighbour g{};
  EXPECT_FALSE(grid.nearest_within({0.0f, 0.0f, 0.0f}, 1.0f, g));
  grid.build(none, GridPlane::kXy);
  int calls = 0;
  grid.for_each_within_xy({0.0f, 0.0f}, 1.0f,
                          [&](std::uint32_t, const Eigen::Vector2f&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(PointGrid, AllPointsInOneCell) {
  std::vector<LidarPoint> pts(300);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i] = LidarPoint{};
    pts[i].x = 5.1f + 0.001f * static_cast<float>(i);
    pts[i].y = 5.5f;
    pts[i].z = 0.5f;
  }
  PointGrid grid(PointGridConfig{300, 1024, 1.0f});
  grid.build(pts, GridPlane::kXyz);
  GridNeighbour g{};
  ASSERT_TRUE(grid.nearest_within({5.2001f, 5.5f, 0.5f}, 1.0f, g));
  EXPECT_EQ(g.index, 100u);
  ASSERT_TRUE(grid.nearest_within({4.5f, 5.5f, 0.5f}, 1.0f, g));
  EXPECT_EQ(g.index, 0u);
  EXPECT_FALSE(grid.nearest_within({3.0f, 5.5f, 0.5f}, 1.0f, g));
  grid.build(pts, GridPlane::kXy);
  std::size_t calls = 0;
  grid.for_each_within_xy({5.3f, 5.5f}, 1.0f,
                          [&](std::uint32_t, const Eigen::Vector2f&) { ++calls; });
  EXPECT_EQ(calls, 300u);
}

TEST(PointGrid, OverflowDropsTheTailAndCountsIt) {
  const auto pts = random_cloud(150, 3.0f, 3);
  PointGrid grid(PointGridConfig{100, 256, 1.0f});
  const auto stats = grid.build(pts, GridPlane::kXyz);
  EXPECT_EQ(stats.indexed, 100u);
  EXPECT_EQ(stats.dropped_overflow, 50u);
  EXPECT_EQ(grid.size(), 100u);
  // Answers are those of brute force over the first 100 points only.
  for (std::size_t i = 0; i < pts.size(); ++i) {
    GridNeighbour g{}, b{};
    const Eigen::Vector3f q = xyz(pts[i]);
    ASSERT_EQ(grid.nearest_within(q, 1.0f, g), brute_nearest(pts, 100, q, 1.0f, b));
    EXPECT_EQ(g.index, b.index);
    EXPECT_LT(g.index, 100u);
  }
}

TEST(PointGrid, NonFinitePointsAreDroppedAndCounted) {
  auto pts = random_cloud(10, 1.0f, 5);
  pts[3].x = std::numeric_limits<float>::quiet_NaN();
  pts[7].z = std::numeric_limits<float>::infinity();
  PointGrid grid(PointGridConfig{10, 64, 1.0f});
  const auto stats = grid.build(pts, GridPlane::kXyz);
  EXPECT_EQ(stats.indexed, 8u);
  EXPECT_EQ(stats.dropped_non_finite, 2u);
  GridNeighbour g{};
  ASSERT_TRUE(grid.nearest_within(xyz(pts[4]), 0.5f, g));
  EXPECT_EQ(g.index, 4u);
}

TEST(PointGrid, NearestOnAnXyGridAnswersNothing) {
  const auto pts = random_cloud(100, 2.0f, 1);
  PointGrid grid(PointGridConfig{100, 64, 1.0f});
  grid.build(pts, GridPlane::kXy);
  GridNeighbour g{};
  EXPECT_FALSE(grid.nearest_within(xyz(pts[0]), 1.0f, g));
}

TEST(PointGrid, RadiusIsStrict) {
  std::vector<LidarPoint> pts(1);
  pts[0] = LidarPoint{};
  pts[0].x = 1.0f;  // exactly 1 m from the origin
  PointGrid grid(PointGridConfig{1, 64, 1.0f});
  grid.build(pts, GridPlane::kXyz);
  GridNeighbour g{};
  EXPECT_FALSE(grid.nearest_within({0.0f, 0.0f, 0.0f}, 1.0f, g));
  EXPECT_TRUE(grid.nearest_within({0.0f, 0.0f, 0.0f}, 1.001f, g));
}

TEST(PointGrid, RejectsBadConfig) {
  EXPECT_THROW(PointGrid(PointGridConfig{0, 64, 1.0f}), std::invalid_argument);
  EXPECT_THROW(PointGrid(PointGridConfig{10, 64, 0.0f}), std::invalid_argument);
}

}  // namespace
