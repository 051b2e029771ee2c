// Dynamic removal on hand-computed Mahalanobis distances.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/fusion/dynamic_point_filter.hpp"
#include "core/fusion/point_grid.hpp"

namespace {

using namespace lrodom::core;

LidarPoint at(float x, float y, float z = 0.0f) {
  LidarPoint p{};
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

// The paper's gate, whatever the default extent prior.
DynamicFilterConfig paper() {
  DynamicFilterConfig c;
  c.object_extent_sigma_m = 0.0f;
  return c;
}

std::vector<std::uint32_t> run(const std::vector<LidarPoint>& pts, const DynamicTarget& t,
                               std::vector<std::uint8_t>& keep, DynamicFilterStats* stats = nullptr,
                               const DynamicFilterConfig& config = paper()) {
  PointGrid grid(PointGridConfig{1000, 256, 1.0f});
  grid.build(pts, GridPlane::kXy);
  DynamicPointFilter filter{config};
  std::vector<std::uint32_t> removed(pts.size());
  const auto s = filter.remove({&t, 1}, grid, keep, removed);
  removed.resize(s.removed);
  std::sort(removed.begin(), removed.end());
  if (stats) *stats = s;
  return removed;
}

TEST(DynamicPointFilter, AxisAlignedCovariance) {
  // sigma_x = 0.2 m, sigma_y = 0.1 m around (5, 2): m = dx^2 / 0.04 + dy^2 / 0.01.
  DynamicTarget t{{5.0f, 2.0f}, Eigen::Matrix2f{{0.04f, 0.0f}, {0.0f, 0.01f}}};
  const std::vector<LidarPoint> pts{
      at(5.5f, 2.0f),        // 0: 6.25, removed
      at(5.7f, 2.0f),        // 1: 12.25, kept
      at(5.0f, 2.3f, 1.5f),  // 2: 9.0, removed (height does not matter)
      at(5.0f, 1.69f),       // 3: 9.61, kept
      at(5.4f, 2.2f),        // 4: 4 + 4 = 8, removed
      at(4.8f, 1.75f),       // 5: 1 + 6.25 = 7.25, removed
      at(4.6f, 2.25f),       // 6: 4 + 6.25 = 10.25, kept
      at(8.0f, 2.0f),        // 7: outside R_thres
  };
  std::vector<std::uint8_t> keep(pts.size(), 1);
  DynamicFilterStats s;
  EXPECT_EQ(run(pts, t, keep, &s), (std::vector<std::uint32_t>{0, 2, 4, 5}));
  EXPECT_EQ(s.candidates, 7u);
  EXPECT_EQ(keep, (std::vector<std::uint8_t>{0, 1, 0, 1, 0, 0, 1, 1}));
}

TEST(DynamicPointFilter, RotatedCovariance) {
  // The same 0.2 / 0.1 m spreads with the major axis at 30 deg: C = R diag R^T.
  const float a = static_cast<float>(std::numbers::pi / 6.0);
  Eigen::Matrix2f r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  const Eigen::Matrix2f c = r * Eigen::Vector2f{0.04f, 0.01f}.asDiagonal() * r.transpose();
  DynamicTarget t{{0.0f, 0.0f}, c};
  const Eigen::Vector2f major = r.col(0);
  const Eigen::Vector2f minor = r.col(1);
  const auto p = [](const Eigen::Vector2f& v) { return at(v.x(), v.y()); };
  const std::vector<LidarPoint> pts{
      p(0.55f * major),  // 0: 7.5625, removed
      p(0.55f * minor),  // 1: 30.25, kept
      p(Eigen::Vector2f{0.55f,
                        0.0f}),  // 2: along x: 0.3025 (cos^2/0.04 + sin^2/0.01) = 13.23, kept
      p(0.25f * minor),          // 3: 6.25, removed
  };
  std::vector<std::uint8_t> keep(pts.size(), 1);
  EXPECT_EQ(run(pts, t, keep), (std::vector<std::uint32_t>{0, 3}));
}

TEST(DynamicPointFilter, RadiusBoundsAWideGate) {
  // A 2 m spread would gate in everything nearby; R_thres = 1 m still bounds the search.
  DynamicTarget t{{0.0f, 0.0f}, Eigen::Matrix2f{{4.0f, 0.0f}, {0.0f, 4.0f}}};
  const std::vector<LidarPoint> pts{at(0.95f, 0.0f), at(1.05f, 0.0f), at(0.0f, -0.99f)};
  std::vector<std::uint8_t> keep(pts.size(), 1);
  EXPECT_EQ(run(pts, t, keep), (std::vector<std::uint32_t>{0, 2}));
}

TEST(DynamicPointFilter, PointsNotKeptAreNotCandidatesAndSingularTargetsSkipped) {
  DynamicTarget t{{0.0f, 0.0f}, Eigen::Matrix2f{{0.04f, 0.0f}, {0.0f, 0.04f}}};
  const std::vector<LidarPoint> pts{at(0.1f, 0.0f), at(0.0f, 0.1f)};
  std::vector<std::uint8_t> keep{0, 1};
  DynamicFilterStats s;
  EXPECT_EQ(run(pts, t, keep, &s), (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(s.candidates, 1u);

  DynamicTarget flat{{0.0f, 0.0f}, Eigen::Matrix2f{{0.04f, 0.0f}, {0.0f, 0.0f}}};
  keep = {1, 1};
  EXPECT_TRUE(run(pts, flat, keep, &s).empty());
  EXPECT_EQ(s.singular_targets, 1u);
}

TEST(DynamicPointFilter, FullOutputIsCounted) {
  DynamicTarget t{{0.0f, 0.0f}, Eigen::Matrix2f{{0.04f, 0.0f}, {0.0f, 0.04f}}};
  const std::vector<LidarPoint> pts{at(0.1f, 0.0f), at(0.0f, 0.1f), at(0.05f, 0.05f)};
  PointGrid grid(PointGridConfig{10, 64, 1.0f});
  grid.build(pts, GridPlane::kXy);
  std::vector<std::uint8_t> keep(3, 1);
  std::vector<std::uint32_t> removed(2);
  const auto s = DynamicPointFilter{paper()}.remove({&t, 1}, grid, keep, removed);
  EXPECT_EQ(s.removed, 3u);
  EXPECT_EQ(s.removed_overflow, 1u);
  EXPECT_EQ(keep, (std::vector<std::uint8_t>{0, 0, 0}));
}

TEST(DynamicPointFilter, ExtentPriorWidensTheGateIsotropically) {
  // A pedestrian's radar point at 10 m straight ahead: sigma 0.09 m across (y), 0.02 m along
  // (x). With s = 0.3 m: C + s^2 I = diag(0.0004 + 0.09, 0.0081 + 0.09) = diag(0.0904, 0.0981).
  DynamicTarget t{{10.0f, 0.0f}, Eigen::Matrix2f{{0.0004f, 0.0f}, {0.0f, 0.0081f}}};
  const std::vector<LidarPoint> pts{
      at(10.9f, 0.0f),    // 0: 0.81 / 0.0904 = 8.96, removed (paper: 2025)
      at(10.0f, 0.9f),    // 1: 0.81 / 0.0981 = 8.26, removed (paper: 100)
      at(10.0f, -0.95f),  // 2: 0.9025 / 0.0981 = 9.20, removed
      at(10.95f, 0.0f),   // 3: 0.9025 / 0.0904 = 9.98, kept
      at(10.6f, 0.6f),    // 4: 0.36 / 0.0904 + 0.36 / 0.0981 = 3.98 + 3.67 = 7.65, removed
      at(10.7f, 0.7f),    // 5: 0.49 / 0.0904 + 0.49 / 0.0981 = 5.42 + 4.99 = 10.41, kept
      at(10.05f, 0.1f),   // 6: paper: 0.0025 / 0.0004 + 0.01 / 0.0081 = 6.25 + 1.23 = 7.48
  };
  DynamicFilterConfig wide = paper();
  wide.object_extent_sigma_m = 0.3f;
  std::vector<std::uint8_t> keep(pts.size(), 1);
  EXPECT_EQ(run(pts, t, keep, nullptr, wide), (std::vector<std::uint32_t>{0, 1, 2, 4, 6}));
  // The paper's gate on the same points: only the one almost on the radar point.
  keep.assign(pts.size(), 1);
  EXPECT_EQ(run(pts, t, keep), (std::vector<std::uint32_t>{6}));
}

TEST(DynamicPointFilter, ExtentPriorMakesAPointTargetUsableAndRadiusStillBounds) {
  // A zero covariance is singular for the paper's gate; with s = 0.5 m it is 0.25 I, a gate of
  // sqrt(9.21 * 0.25) = 1.52 m, cut to R_thres = 1 m.
  DynamicTarget t{{0.0f, 0.0f}, Eigen::Matrix2f::Zero()};
  const std::vector<LidarPoint> pts{at(0.99f, 0.0f), at(0.0f, 1.01f), at(0.7f, -0.7f)};
  std::vector<std::uint8_t> keep(pts.size(), 1);
  DynamicFilterStats s;
  EXPECT_TRUE(run(pts, t, keep, &s).empty());
  EXPECT_EQ(s.singular_targets, 1u);
  DynamicFilterConfig wide = paper();
  wide.object_extent_sigma_m = 0.5f;
  keep.assign(pts.size(), 1);
  EXPECT_EQ(run(pts, t, keep, &s, wide), (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(s.singular_targets, 0u);
}

}  // namespace
