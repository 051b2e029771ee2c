// Degeneracy detection on hand-built geometry: a LiDAR wall 10 m ahead (LiDAR frame), static
// radar points on it, parts of the wall removed to blind the LiDAR.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/fusion/degeneracy_detector.hpp"
#include "core/fusion/point_grid.hpp"
#include "test/core/fusion/wall_targets.hpp"

namespace {

using namespace lrodom::core;
using lrodom::test::targets_on_wall;

constexpr double kDeg = std::numbers::pi / 180.0;

// Points every 0.2 m on the wall x = 10, y in [-10, 10], z in [-2, 2]; keep(y) decides which.
template <typename Keep>
std::vector<LidarPoint> wall(Keep keep) {
  std::vector<LidarPoint> pts;
  for (int iy = -50; iy <= 50; ++iy) {
    for (int iz = -10; iz <= 10; ++iz) {
      const float y = 0.2f * static_cast<float>(iy);
      if (!keep(y)) continue;
      LidarPoint p{};
      p.x = 10.0f;
      p.y = y;
      p.z = 0.2f * static_cast<float>(iz);
      pts.push_back(p);
    }
  }
  return pts;
}

// The paper's decision (pooled ratio, no hysteresis, nearest rule), whatever the defaults.
DegeneracyConfig paper() {
  DegeneracyConfig c;
  c.match_rule = MatchRule::kNearest;
  c.scan_decision = ScanDecision::kPooledRatio;
  c.hysteresis_scans = 0;
  return c;
}

struct Fixture {
  PointGrid grid{PointGridConfig{10000, 4096, 1.0f}};
};

TEST(DegeneracyDetector, AllRadarPointsOnLidarSurfacesGiveRatioOne) {
  Fixture f;
  f.grid.build(wall([](float) { return true; }), GridPlane::kXyz);
  DegeneracyDetector det(paper(), 2);
  const auto& r = det.update(targets_on_wall(), f.grid);
  EXPECT_EQ(r.considered, 12);
  EXPECT_EQ(r.matched, 12);
  EXPECT_FLOAT_EQ(r.ratio, 1.0f);
  EXPECT_TRUE(r.decided);
  EXPECT_TRUE(r.lidar_usable);
}

TEST(DegeneracyDetector, HalfTheLidarGoneGivesHalfAndNotUsable) {
  Fixture f;
  // The right half of the wall (y < 0) is hidden, as by smoke that returns nothing.
  f.grid.build(wall([](float y) { return y >= 0.0f; }), GridPlane::kXyz);
  DegeneracyDetector det(paper(), 2);
  const auto& r = det.update(targets_on_wall(), f.grid);
  EXPECT_EQ(r.considered, 12);
  EXPECT_EQ(r.matched, 6);
  EXPECT_FLOAT_EQ(r.ratio, 0.5f);
  EXPECT_FALSE(r.lidar_usable);
  EXPECT_TRUE(r.switched);
  // Per sector: sector 0 (the right) all unmatched, sector 1 all matched.
  EXPECT_EQ(r.sectors[0].considered, 6);
  EXPECT_EQ(r.sectors[0].matched, 0);
  EXPECT_TRUE(r.sectors[0].degraded);
  EXPECT_EQ(r.sectors[1].matched, 6);
  EXPECT_FALSE(r.sectors[1].degraded);
}

TEST(DegeneracyDetector, MatchDistanceIsTheThreshold) {
  Fixture f;
  f.grid.build(wall([](float) { return true; }), GridPlane::kXyz);
  DegeneracyDetector det(paper(), 1);
  std::vector<StaticTarget> t;
  for (int k = 0; k < 10; ++k) t.push_back({{9.05f, 0.1f * static_cast<float>(k), 0.0f}, 0});
  for (int k = 0; k < 5; ++k) t.push_back({{8.9f, 0.1f * static_cast<float>(k), 0.0f}, 0});
  const auto& r = det.update(t, f.grid);  // 0.95 m matches, 1.1 m does not
  EXPECT_EQ(r.matched, 10);
  EXPECT_EQ(r.considered, 15);
}

TEST(DegeneracyDetector, TooFewPointsKeepThePreviousDecision) {
  Fixture f;
  DegeneracyDetector det(paper(), 2);
  f.grid.build(wall([](float y) { return y >= 0.0f; }), GridPlane::kXyz);
  ASSERT_FALSE(det.update(targets_on_wall(), f.grid).lidar_usable);
  // Nine points, all matched: would say usable, but nine is below the minimum of ten.
  f.grid.build(wall([](float) { return true; }), GridPlane::kXyz);
  auto few = targets_on_wall();
  few.resize(9);
  const auto& r = det.update(few, f.grid);
  EXPECT_EQ(r.considered, 9);
  EXPECT_FLOAT_EQ(r.ratio, 1.0f);
  EXPECT_FALSE(r.decided);
  EXPECT_FALSE(r.lidar_usable);
  // Ten decide.
  few = targets_on_wall();
  few.resize(10);
  EXPECT_TRUE(det.update(few, f.grid).lidar_usable);
}

TEST(DegeneracyDetector, HysteresisNeedsKConsecutiveScans) {
  Fixture f;
  DegeneracyConfig cfg = paper();
  cfg.hysteresis_scans = 3;
  DegeneracyDetector det(cfg, 2);
  PointGrid good{PointGridConfig{10000, 4096, 1.0f}};
  good.build(wall([](float) { return true; }), GridPlane::kXyz);
  f.grid.build(wall([](float y) { return y >= 0.0f; }), GridPlane::kXyz);
  const auto t = targets_on_wall();
  EXPECT_TRUE(det.update(t, f.grid).lidar_usable);  // bad 1
  EXPECT_TRUE(det.update(t, f.grid).lidar_usable);  // bad 2
  EXPECT_TRUE(det.update(t, good).lidar_usable);    // good: the streak restarts
  EXPECT_TRUE(det.update(t, f.grid).lidar_usable);  // bad 1
  EXPECT_TRUE(det.update(t, f.grid).lidar_usable);  // bad 2
  auto few = t;
  few.resize(5);
  EXPECT_TRUE(det.update(few, f.grid).lidar_usable);  // undecided: neither counts nor resets
  EXPECT_FALSE(det.update(t, f.grid).lidar_usable);   // bad 3: switch
  EXPECT_FALSE(det.update(t, good).lidar_usable);     // good 1
  EXPECT_FALSE(det.update(t, good).lidar_usable);     // good 2
  EXPECT_TRUE(det.update(t, good).lidar_usable);      // good 3: back
}

TEST(DegeneracyDetector, RadarPointsBelowTheLowestBeamDoNotCount) {
  Fixture f;
  f.grid.build(wall([](float) { return true; }), GridPlane::kXyz);
  auto t = targets_on_wall();
  // 20 returns from the ground 3-5 m ahead, 1.4 m below the LiDAR: elevation about -16 to
  // -25 deg, under the VLP-16's -15 deg beam (minus the 1 deg margin): the LiDAR cannot see them.
  for (int k = 0; k < 20; ++k) {
    t.push_back({{3.0f + 0.1f * static_cast<float>(k), 0.5f, -1.4f}, 1});
  }
  // Beyond the LiDAR's range.
  t.push_back({{120.0f, 0.0f, 0.0f}, 1});
  DegeneracyDetector det(paper(), 2);
  const auto& r = det.update(t, f.grid);
  EXPECT_EQ(r.static_points, 33);
  EXPECT_EQ(r.considered, 12);
  EXPECT_EQ(r.matched, 12);
  EXPECT_TRUE(r.lidar_usable);

  // Without the gate the same scan reads as blinded: 12 of 33.
  DegeneracyConfig open = paper();
  open.coverage.min_elevation_rad = -89.0 * kDeg;
  open.coverage.max_elevation_rad = 89.0 * kDeg;
  open.coverage.max_range_m = 1000.0;
  DegeneracyDetector ungated(open, 2);
  const auto& u = ungated.update(t, f.grid);
  EXPECT_EQ(u.considered, 33);
  EXPECT_FALSE(u.lidar_usable);
}

TEST(DegeneracyDetector, CoverageEdgesWithMargin) {
  DegeneracyDetector det(paper(), 1);
  const auto at = [](double el_deg, double range) {
    const double el = el_deg * kDeg;
    return Eigen::Vector3f{static_cast<float>(range * std::cos(el)), 0.0f,
                           static_cast<float>(range * std::sin(el))};
  };
  EXPECT_TRUE(det.in_coverage(at(-13.9, 10.0)));
  EXPECT_FALSE(det.in_coverage(at(-14.1, 10.0)));  // inside the beam, but within the margin
  EXPECT_TRUE(det.in_coverage(at(13.9, 10.0)));
  EXPECT_FALSE(det.in_coverage(at(14.1, 10.0)));
  EXPECT_FALSE(det.in_coverage(at(0.0, 0.4)));  // closer than the minimum range
  EXPECT_TRUE(det.in_coverage(at(0.0, 99.0)));
  EXPECT_FALSE(det.in_coverage(at(0.0, 101.0)));
}

TEST(DegeneracyDetector, SectorsWithTooFewPointsKeepTheirState) {
  Fixture f;
  f.grid.build(wall([](float y) { return y >= 0.0f; }), GridPlane::kXyz);
  DegeneracyConfig cfg = paper();
  cfg.min_sector_points = 7;  // each sector here has 6
  DegeneracyDetector det(cfg, 2);
  const auto& r = det.update(targets_on_wall(), f.grid);
  EXPECT_FALSE(r.sectors[0].decided);
  EXPECT_FALSE(r.sectors[0].degraded);
  EXPECT_FALSE(r.lidar_usable);  // the scan as a whole has 12 >= 10
}

TEST(DegeneracyDetector, EverySectorDecisionNeedsAllDecidedSectorsDegraded) {
  Fixture f;
  // Four sectors of three points: y = -2..-7 split into sectors 0 (|y| <= 4) and 1, y = 2..7
  // into 2 and 3.
  std::vector<StaticTarget> t = targets_on_wall();
  for (StaticTarget& p : t) {
    const float y = p.lidar_position.y();
    p.sector = (y < 0.0f ? 0 : 2) + (std::abs(y) > 4.5f ? 1 : 0);
  }
  DegeneracyConfig cfg = paper();
  cfg.scan_decision = ScanDecision::kEverySector;
  cfg.min_sector_points = 3;
  DegeneracyDetector det(cfg, 4);
  DegeneracyDetector pooled(
      [&] {
        DegeneracyConfig c = cfg;
        c.scan_decision = ScanDecision::kPooledRatio;
        return c;
      }(),
      4);

  // The right half hidden: pooled 6 / 12 reads blind, but sectors 2 and 3 see.
  f.grid.build(wall([](float y) { return y >= 0.0f; }), GridPlane::kXyz);
  EXPECT_FALSE(pooled.update(t, f.grid).lidar_usable);
  const auto& r = det.update(t, f.grid);
  EXPECT_FLOAT_EQ(r.ratio, 0.5f);
  EXPECT_TRUE(r.decided);
  EXPECT_TRUE(r.lidar_usable);
  EXPECT_TRUE(r.sectors[0].degraded);
  EXPECT_TRUE(r.sectors[1].degraded);
  EXPECT_FALSE(r.sectors[2].degraded);
  EXPECT_FALSE(r.sectors[3].degraded);

  // All hidden but y > 6.5, near two points of sector 3 (2 of 3, under usable_ratio 0.7): every
  // sector counts as degraded for the scan. Sector 3's own decision is taken at
  // sector_usable_ratio (0.3): 2 of 3 keeps it clear.
  ASSERT_FLOAT_EQ(cfg.sector_usable_ratio, 0.3f);
  f.grid.build(wall([](float y) { return y > 6.5f; }), GridPlane::kXyz);
  const auto& all = det.update(t, f.grid);
  EXPECT_EQ(all.matched, 2);
  EXPECT_FLOAT_EQ(all.sectors[3].ratio, 2.0f / 3.0f);
  EXPECT_FALSE(all.lidar_usable);
  EXPECT_TRUE(all.switched);
  EXPECT_TRUE(all.sectors[2].degraded);
  EXPECT_FALSE(all.sectors[3].degraded);

  // Only two sectors decided (three needed): the decision is kept.
  f.grid.build(wall([](float) { return true; }), GridPlane::kXyz);
  std::vector<StaticTarget> two(t.begin(), t.begin() + 6);  // y = -2, 2, -3, 3, -4, 4
  const auto& held = det.update(two, f.grid);
  EXPECT_FALSE(held.decided);
  EXPECT_FALSE(held.lidar_usable);
}

}  // namespace
