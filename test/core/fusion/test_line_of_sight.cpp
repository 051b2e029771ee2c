// The line-of-sight match rule and its range image, on hand-built scans: a VLP-16's rays (its 16
// ring elevations, one firing every 0.2 deg) cast at a wall 10 m ahead of the LiDAR, each ray
// kept, lost, or stopped early (smoke) by rule.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/fusion/degeneracy_detector.hpp"
#include "core/fusion/input_selector.hpp"
#include "core/fusion/point_grid.hpp"
#include "core/fusion/range_image.hpp"
#include "test/core/fusion/synthetic_scene.hpp"
#include "test/core/fusion/wall_targets.hpp"

namespace {

using namespace lrodom::core;
using lrodom::test::targets_on_wall;

constexpr double kDeg = std::numbers::pi / 180.0;
// The default window: +-1.5 deg of elevation, +-1 deg of azimuth.
constexpr float kRingWindow = static_cast<float>(1.5 * kDeg);
constexpr float kAzimuthWindow = static_cast<float>(1.0 * kDeg);

enum class Ray { kHit, kLost, kSmoke };

// A LiDAR point on ray (ring elevation el, clockwise azimuth az) at distance t.
LidarPoint ray_point(int ring, double el_deg, double az_cw_deg, double t) {
  const double el = el_deg * kDeg;
  const double az = az_cw_deg * kDeg;
  LidarPoint p{};
  p.x = static_cast<float>(t * std::cos(el) * std::cos(az));
  p.y = static_cast<float>(-t * std::cos(el) * std::sin(az));  // clockwise: right is -y
  p.z = static_cast<float>(t * std::sin(el));
  p.ring = static_cast<std::uint8_t>(ring);
  const long cdeg = std::lround(az_cw_deg * 100.0);
  p.azimuth_cdeg = static_cast<std::uint16_t>(((cdeg % 36000) + 36000) % 36000);
  return p;
}

// Rays from az_cw -60 to +60 deg (0.2 deg apart) on the 16 rings at the wall x = wall_x(y), a
// function of the side; fate(ring, step) decides each ray; a smoke ray returns 2 m early.
template <typename WallX, typename Fate>
std::vector<LidarPoint> scan_of(WallX wall_x, Fate fate) {
  std::vector<LidarPoint> pts;
  for (int s = -300; s <= 300; ++s) {
    const double az = 0.2 * s;
    for (int ring = 0; ring < 16; ++ring) {
      const double el = -15.0 + 2.0 * ring;
      const Ray f = fate(ring, s);
      if (f == Ray::kLost) continue;
      // Side of the ray: az_cw > 0 looks right (y < 0).
      const double x = wall_x(az > 0.0 ? -1.0 : 1.0);
      double t = x / (std::cos(el * kDeg) * std::cos(az * kDeg));
      if (f == Ray::kSmoke) t -= 2.0;
      pts.push_back(ray_point(ring, el, az, t));
    }
  }
  return pts;
}

std::vector<LidarPoint> clear_wall() {
  return scan_of([](double) { return 10.0; }, [](int, int) { return Ray::kHit; });
}

// The line-of-sight rule with the paper's pooled decision and no hysteresis: the cases here
// are single scans, one or two sectors.
DegeneracyConfig line_of_sight() {
  DegeneracyConfig c;
  c.match_rule = MatchRule::kLineOfSight;
  c.scan_decision = ScanDecision::kPooledRatio;
  c.hysteresis_scans = 0;
  return c;
}

DegeneracyConfig nearest_rule() {
  DegeneracyConfig c = line_of_sight();
  c.match_rule = MatchRule::kNearest;
  return c;
}

struct Scene {
  RangeImage image{RangeImageConfig{}};
  PointGrid grid{PointGridConfig{20000, 4096, 1.0f}};
  void build(const std::vector<LidarPoint>& pts) {
    image.build(pts);
    grid.build(pts, GridPlane::kXyz);
  }
};

TEST(RangeImage, CellsKeepTheNearestRangeInVelodyneAzimuth) {
  RangeImage image{RangeImageConfig{}};
  EXPECT_EQ(image.rows(), 16u);
  EXPECT_EQ(image.columns(), 720u);
  // Two returns in one cell (ring 8 = +1 deg, az_cw 90.1 and 90.3 deg: column 180), and a ring
  // past the image.
  std::vector<LidarPoint> pts{ray_point(8, 1.0, 90.1, 7.0), ray_point(8, 1.0, 90.3, 5.0),
                              ray_point(16, 1.0, 90.1, 5.0)};
  const RangeImageBuildStats s = image.build(pts);
  EXPECT_EQ(s.indexed, 2u);
  EXPECT_EQ(s.dropped_ring, 1u);
  EXPECT_NEAR(image.cell(8, 180), 5.0f, 1e-4f);
  EXPECT_EQ(image.cell(8, 181), 0.0f);
  EXPECT_EQ(image.cell(7, 180), 0.0f);
  // az_cw 90 deg is to the right: (0, -5, z) sees the 5 m return (ring 8 only: ring 7 is at
  // -1 deg, 2 deg off), blocks nothing; columns 178..182, so 4 empty.
  const SightCounts c =
      image.look(Eigen::Vector3f{0.0f, -5.0f, 0.1f}, 1.0f, kRingWindow, kAzimuthWindow);
  EXPECT_EQ(c.sees, 1);
  EXPECT_EQ(c.blocked, 0);
  EXPECT_EQ(c.beyond, 0);
  EXPECT_EQ(c.empty, 4);
  // Rebuilding clears.
  image.build({});
  EXPECT_EQ(image.cell(8, 180), 0.0f);
}

TEST(RangeImage, WindowWrapsAroundZeroAzimuth) {
  RangeImage image{RangeImageConfig{}};
  std::vector<LidarPoint> pts{ray_point(8, 1.0, 359.8, 10.0), ray_point(8, 1.0, 0.2, 10.0)};
  image.build(pts);
  // az_cw 0.06 deg (off a column border): columns floor(-1.88) .. floor(2.11).
  const SightCounts c =
      image.look(Eigen::Vector3f{10.0f, -0.01f, 0.17f}, 1.0f, kRingWindow, kAzimuthWindow);
  EXPECT_EQ(c.sees, 2);  // columns 719 and 0
  EXPECT_EQ(c.empty, 3);
}

TEST(LineOfSight, ClearWallGivesRatioOne) {
  Scene s;
  s.build(clear_wall());
  DegeneracyDetector det(line_of_sight(), 2);
  const auto& r = det.update(targets_on_wall(), s.image);
  EXPECT_EQ(r.considered, 12);
  EXPECT_EQ(r.matched, 12);
  EXPECT_FLOAT_EQ(r.ratio, 1.0f);
  EXPECT_TRUE(r.lidar_usable);
  EXPECT_EQ(r.looked_past, 0);
}

TEST(LineOfSight, WallWithMostRaysLostFailsWhereNearestStillMatches) {
  // 80 % of the rays lost at random (as in the simulator's degraded scans, where about a fifth
  // still reach a surface). mt19937's sequence is fixed by the standard.
  std::mt19937 rng(7);
  std::vector<bool> lost(601 * 16);
  for (std::size_t i = 0; i < lost.size(); ++i) lost[i] = rng() % 10 < 8;
  Scene s;
  s.build(scan_of([](double) { return 10.0; },
                  [&](int ring, int step) {
                    return lost[static_cast<std::size_t>((step + 300) * 16 + ring)] ? Ray::kLost
                                                                                    : Ray::kHit;
                  }));
  // The paper's rule: a fifth of the rays still leave a point within 1 m of every radar point.
  DegeneracyDetector nearest(nearest_rule(), 2);
  const auto& n = nearest.update(targets_on_wall(), s.grid);
  EXPECT_EQ(n.considered, 12);
  EXPECT_GE(n.ratio, 0.99f);
  EXPECT_TRUE(n.lidar_usable);
  // Line of sight: most cells around each point are empty.
  DegeneracyDetector los(line_of_sight(), 2);
  const auto& l = los.update(targets_on_wall(), s.image);
  EXPECT_EQ(l.considered, 12);
  EXPECT_LT(l.ratio, 0.7f);
  EXPECT_FALSE(l.lidar_usable);
}

TEST(LineOfSight, SmokeReturnsInFrontBlock) {
  Scene s;
  // Smoke in front of the right half of the wall returns every ray 2 m early.
  s.build(scan_of([](double) { return 10.0; },
                  [](int, int step) { return step > 0 ? Ray::kSmoke : Ray::kHit; }));
  const SightCounts c =
      s.image.look(Eigen::Vector3f{9.95f, -4.0f, 0.3f}, 1.0f, kRingWindow, kAzimuthWindow);
  EXPECT_EQ(c.sees, 0);
  EXPECT_EQ(c.empty, 0);
  EXPECT_GT(c.blocked, 0);
  DegeneracyDetector det(line_of_sight(), 2);
  const auto& r = det.update(targets_on_wall(), s.image);
  EXPECT_EQ(r.considered, 12);
  EXPECT_EQ(r.matched, 6);
  EXPECT_TRUE(r.sectors[0].degraded);
  EXPECT_EQ(r.sectors[0].matched, 0);
  EXPECT_FALSE(r.sectors[1].degraded);
  EXPECT_FALSE(r.lidar_usable);
}

TEST(LineOfSight, BeyondCellsAreIgnored) {
  Scene s;
  // The right half of the wall at 10 m, the left half 20 m away: at the edge the LiDAR looks
  // past the near wall's corner.
  s.build(scan_of([](double side) { return side < 0.0 ? 10.0 : 20.0; },
                  [](int, int) { return Ray::kHit; }));
  // A radar point on the near wall's edge: left columns look beyond, right columns see it.
  const Eigen::Vector3f edge{9.95f, -0.05f, 0.3f};
  const SightCounts c = s.image.look(edge, 1.0f, kRingWindow, kAzimuthWindow);
  EXPECT_GT(c.sees, 0);
  EXPECT_GT(c.beyond, 0);
  EXPECT_EQ(c.against(), 0);
  // A radar point the LiDAR looks straight past (a post the radar saw below the LiDAR's view
  // of it): every cell beyond, so it is not considered.
  const Eigen::Vector3f post{12.0f, 3.0f, 0.3f};
  const SightCounts p = s.image.look(post, 1.0f, kRingWindow, kAzimuthWindow);
  EXPECT_EQ(p.sees + p.against(), 0);
  EXPECT_GT(p.beyond, 0);

  std::vector<StaticTarget> t(10, StaticTarget{edge, 0});
  t.push_back(StaticTarget{post, 1});
  DegeneracyDetector det(line_of_sight(), 2);
  const auto& r = det.update(t, s.image);
  EXPECT_EQ(r.static_points, 11);
  EXPECT_EQ(r.considered, 10);
  EXPECT_EQ(r.matched, 10);
  EXPECT_EQ(r.looked_past, 1);
  EXPECT_TRUE(r.lidar_usable);
}

TEST(LineOfSight, ShareThreshold) {
  // Whole columns lost, 3 of every 5: a window of 5 columns on one ring sees 2 and has 3 empty.
  Scene s;
  s.build(scan_of([](double) { return 10.0; },
                  [](int, int step) {
                    const int column = static_cast<int>(std::floor(0.2 * step / 0.5));
                    return ((column % 5) + 5) % 5 < 3 ? Ray::kLost : Ray::kHit;
                  }));
  // az_cw 0.06 deg: columns -2..2; elevation 1 deg: ring 8 only.
  const Eigen::Vector3f p{9.95f, -0.01f, 0.17f};
  const SightCounts c = s.image.look(p, 1.0f, kRingWindow, kAzimuthWindow);
  ASSERT_EQ(c.sees + c.against(), 5);
  ASSERT_EQ(c.sees, 2);  // columns -2 and -1 (718, 719: 3 and 4 mod 5)
  std::vector<StaticTarget> t(10, StaticTarget{p, 0});
  DegeneracyConfig cfg = line_of_sight();
  cfg.line_of_sight_min_share = 0.35f;  // 2 of 5 is enough
  EXPECT_EQ(DegeneracyDetector(cfg, 1).update(t, s.image).matched, 10);
  cfg.line_of_sight_min_share = 0.5f;  // not
  EXPECT_EQ(DegeneracyDetector(cfg, 1).update(t, s.image).matched, 0);
}

TEST(LineOfSight, OnlyPointsInTheCoverageCount) {
  Scene s;
  s.build(clear_wall());
  auto t = targets_on_wall();
  // Ground 3-5 m ahead, 1.4 m below: under the lowest beam; above the highest; out of range.
  for (int k = 0; k < 5; ++k) t.push_back({{3.0f + 0.2f * static_cast<float>(k), 0.5f, -1.4f}, 1});
  t.push_back({{9.95f, 0.0f, 3.5f}, 1});  // 19 deg
  t.push_back({{120.0f, 0.0f, 0.0f}, 1});
  DegeneracyDetector det(line_of_sight(), 2);
  const auto& r = det.update(t, s.image);
  EXPECT_EQ(r.static_points, 19);
  EXPECT_EQ(r.considered, 12);
  EXPECT_EQ(r.matched, 12);
  // A window narrower than half the rings' spacing leaves points between rings unconsidered:
  // z = 0 is 1 deg from the rings at +-1 deg.
  DegeneracyConfig narrow = line_of_sight();
  narrow.line_of_sight_ring_window_deg = 0.5f;
  std::vector<StaticTarget> between(10, StaticTarget{{9.95f, 0.0f, 0.0f}, 0});
  EXPECT_EQ(DegeneracyDetector(narrow, 1).update(between, s.image).considered, 0);
  EXPECT_EQ(DegeneracyDetector(line_of_sight(), 1).update(between, s.image).matched, 10);
}

TEST(RangeImage, RejectsBadConfig) {
  RangeImageConfig c;
  c.ring_count = 0;
  EXPECT_THROW(RangeImage{c}, std::invalid_argument);
  c = RangeImageConfig{};
  c.azimuth_bin_deg = 0.0f;
  EXPECT_THROW(RangeImage{c}, std::invalid_argument);
  c = RangeImageConfig{};
  c.ring_elevations_deg[3] = NAN;
  EXPECT_THROW(RangeImage{c}, std::invalid_argument);
}

TEST(LineOfSight, SelectorOnTheSyntheticStreet) {
  // The VLP-16 scan of the walled yard and 128 radar targets cast onto it, clear and with smoke
  // over the radar's rightmost sector (no LiDAR returns there).
  namespace t = lrodom::test;
  const t::Scene scene;
  LidarScan full(30000);
  t::vlp16_scan(scene, 1813, full);
  LidarScan smoke(30000);
  for (const auto& p : full.points()) {
    if (!t::hidden_by_smoke(p)) smoke.grow(1)[0] = p;
  }
  smoke.start_ns = full.start_ns;
  smoke.end_ns = full.end_ns;
  RadarScan radar;
  RadarSplit split;
  EgoVelocity ego;
  t::radar_targets(scene, 128, 3, radar, split, ego);

  SelectorConfig cfg;
  cfg.mode = SelectorMode::kSector;
  cfg.degeneracy.match_rule = MatchRule::kLineOfSight;
  cfg.degeneracy.hysteresis_scans = 0;  // decide on each scan alone
  InputSelector sel(cfg, t::body_from_lidar(), t::body_from_radar());
  const Eigen::Isometry3d still = Eigen::Isometry3d::Identity();
  const DegeneracyResult clear = sel.select(full, radar, ego, split, still).stats.degeneracy;
  // About 75 targets in the coverage; some near box edges and on the ground see past or miss
  // (the default share 0.7 matches 88 %).
  EXPECT_GT(clear.considered, 60);
  EXPECT_GT(clear.ratio, 0.85f);
  EXPECT_TRUE(clear.lidar_usable);
  EXPECT_FALSE(clear.any_sector_degraded());
  const FusionInput& out = sel.select(smoke, radar, ego, split, still);
  const DegeneracyResult& d = out.stats.degeneracy;
  EXPECT_TRUE(d.lidar_usable);
  EXPECT_EQ(out.mode, FusionMode::kHybrid);
  // Sector 0 (-50 .. -37.5 deg) is all in the plume (-70 .. -35 deg), sector 1 partly.
  EXPECT_GT(d.sectors[0].considered, 0);
  EXPECT_EQ(d.sectors[0].matched, 0);
  EXPECT_TRUE(d.sectors[0].degraded);
  for (int k = 2; k < 8; ++k) EXPECT_FALSE(d.sectors[k].degraded) << k;
}

}  // namespace
