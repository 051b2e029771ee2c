// The input selector on hand-built scenes: the radar points' transform chain, scan and sector
// decisions, dynamic removal through the whole chain, and the held decision without a split.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/fusion/input_selector.hpp"

namespace {

using namespace lrodom::core;

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Isometry3d pose(double yaw_deg, const Eigen::Vector3d& t) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = t;
  return p;
}

void add_radar(RadarScan& r, const Eigen::Vector3d& p) {
  RadarPoint& q = r.points[r.count++];
  q = RadarPoint{};
  q.x = static_cast<float>(p.x());
  q.y = static_cast<float>(p.y());
  q.z = static_cast<float>(p.z());
  q.range_m = static_cast<float>(p.norm());
  q.azimuth_rad = static_cast<float>(std::atan2(p.y(), p.x()));
  q.elevation_rad = static_cast<float>(std::asin(p.z() / p.norm()));
  q.snr_db = 17.0f;
}

void add_lidar(LidarScan& s, float x, float y, float z) {
  auto p = s.grow(1);
  p[0] = LidarPoint{};
  p[0].x = x;
  p[0].y = y;
  p[0].z = z;
  p[0].intensity = 9.0f;
  p[0].time_offset_ns = 1234;
}

EgoVelocity valid_ego() {
  EgoVelocity e;
  e.status = EgoVelocityStatus::kValid;
  e.velocity = Eigen::Vector3d{5.0, 0.0, 0.0};
  e.covariance = Eigen::Matrix3d::Identity() * 1e-4;
  return e;
}

void mark_static(RadarSplit& s, std::uint16_t i) { s.static_targets[s.static_count++] = i; }
void mark_dynamic(RadarSplit& s, std::uint16_t i) { s.dynamic_targets[s.dynamic_count++] = i; }

// The paper's rules (nearest match, pooled ratio, no hysteresis, no extent prior, this scan's
// radar cycle only), whatever the
// defaults: the scenes here are loose points without rings or azimuths, and the gates below are
// hand-computed without a prior.
SelectorConfig small_config(SelectorMode mode) {
  SelectorConfig c;
  c.mode = mode;
  c.degeneracy.match_rule = MatchRule::kNearest;
  c.degeneracy.scan_decision = ScanDecision::kPooledRatio;
  c.degeneracy.hysteresis_scans = 0;
  c.dynamic.object_extent_sigma_m = 0.0f;
  c.dynamic.memory_s = 0.0f;
  c.max_lidar_points = 20000;
  c.grid_buckets = 1u << 12;
  return c;
}

TEST(InputSelector, RadarPointsTakeTheWholeTransformChain) {
  // Radar yawed 90 deg left, 2 m ahead of the body; between the radar's time and the scan's end
  // the body turned 90 deg left and moved, so body points at radar time map to the body at
  // scan end by Rz(-90) p + (0.5, 0, 0); the LiDAR is yawed 90 deg left, 1 m up.
  const Eigen::Isometry3d body_from_radar = pose(90.0, {2.0, 0.0, 0.0});
  const Eigen::Isometry3d body_from_lidar = pose(90.0, {0.0, 0.0, 1.0});
  const Eigen::Isometry3d motion = pose(-90.0, {0.5, 0.0, 0.0});
  InputSelector sel(small_config(SelectorMode::kScan), body_from_lidar, body_from_radar);

  RadarScan radar;
  radar.time_ns = 5'060'000'000;
  RadarSplit split;
  for (std::uint16_t i = 0; i < 12; ++i) {
    add_radar(radar, {10.0, 0.0, 0.0});
    mark_static(split, i);
  }
  LidarScan scan(100);  // empty: the LiDAR sees nothing, so the radar points are used
  scan.start_ns = 5'000'000'000;
  scan.end_ns = 5'100'000'000;
  const FusionInput& out = sel.select(scan, radar, valid_ego(), split, motion);

  ASSERT_EQ(out.mode, FusionMode::kRadar);
  ASSERT_EQ(out.size(), 12u);
  // By hand: radar (10, 0, 0) -> body (2, 10, 0) -> body at scan end (10.5, -2, 0) ->
  // LiDAR Rz(-90) ((10.5, -2, 0) - (0, 0, 1)) = (-2, -10.5, -1).
  const FusionPoint& p = out.points()[0];
  EXPECT_EQ(p.source, PointSource::kRadar);
  EXPECT_NEAR(p.position.x(), -2.0f, 1e-5f);
  EXPECT_NEAR(p.position.y(), -10.5f, 1e-5f);
  EXPECT_NEAR(p.position.z(), -1.0f, 1e-5f);
  EXPECT_EQ(p.time_offset_ns, 60'000'000);
  EXPECT_FLOAT_EQ(p.intensity, 17.0f);
  // The radar sees (10, 0, 0) with sigma_r = 0.0215, sigma_a = 10 sin(0.5 deg) (lateral, radar
  // y), sigma_e = 10 sin(1 deg). LiDAR from radar = Rz(-90) Rz(-90) Rz(90) = Rz(-90): the
  // radar's x (range) becomes the LiDAR's -y, its y (lateral) the LiDAR's x.
  const double sr = 0.0215;
  const double sa = 10.0 * std::sin(0.5 * kDeg);
  const double se = 10.0 * std::sin(1.0 * kDeg);
  const Eigen::Matrix3f expect =
      Eigen::Vector3d{sa * sa, sr * sr, se * se}.asDiagonal().toDenseMatrix().cast<float>();
  EXPECT_LT((p.covariance - expect).norm(), 1e-7f) << p.covariance;
  EXPECT_EQ(out.stats.degeneracy.considered, 12);
  EXPECT_EQ(out.stats.degeneracy.matched, 0);
  EXPECT_EQ(out.stats.radar_points_added, 12u);
  EXPECT_EQ(out.start_ns, scan.start_ns);
  EXPECT_EQ(out.end_ns, scan.end_ns);
  EXPECT_EQ(out.radar_time_ns, radar.time_ns);
}

// A wall 10 m ahead of the LiDAR (y in [-15, 15]), a wall 10 m behind it, and smoke: the wall's
// part in the radar's two rightmost sectors is hidden behind LiDAR returns from a plume 3 m
// ahead. The radar sits 1 m ahead of and 1 m below the LiDAR; its static points lie on the
// front wall, 6 at the middle of each of its 8 sectors.
struct SmokeScene {
  Eigen::Isometry3d body_from_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d body_from_radar = pose(0.0, {1.0, 0.0, -1.0});
  LidarScan scan{20000};
  RadarScan radar;
  RadarSplit split;
  std::size_t smoke_points = 0;
  std::size_t rear_points = 0;

  SmokeScene() {
    const double right_border = std::tan(-25.0 * kDeg) * 9.0;  // y of the sector 1/2 border
    for (int iy = -75; iy <= 75; ++iy) {
      for (int iz = -4; iz <= 4; ++iz) {
        const float y = 0.2f * static_cast<float>(iy);
        const float z = 0.25f * static_cast<float>(iz);
        if (y >= right_border) add_lidar(scan, 10.0f, y, z);
      }
    }
    for (int iy = -23; iy <= -10; ++iy) {
      for (int iz = -2; iz <= 2; ++iz) {
        add_lidar(scan, 3.0f, 0.1f * static_cast<float>(iy), 0.25f * static_cast<float>(iz));
        ++smoke_points;
      }
    }
    for (int iy = -25; iy <= 25; ++iy) {
      add_lidar(scan, -10.0f, 0.2f * static_cast<float>(iy), 0.0f);
      ++rear_points;
    }
    scan.start_ns = 0;
    scan.end_ns = 100'000'000;
    for (int s = 0; s < 8; ++s) {
      const double az = (-50.0 + 12.5 * (s + 0.5)) * kDeg;
      for (int k = 0; k < 6; ++k) {
        add_radar(radar, {9.0, 9.0 * std::tan(az), 0.5 + 0.2 * k});
        mark_static(split, static_cast<std::uint16_t>(radar.count - 1));
      }
    }
    radar.time_ns = 50'000'000;
  }

  // The sector of a LiDAR-frame point as the radar sees it, by atan2: -1 outside +-50 deg.
  static int sector_of(const Eigen::Vector3f& p_lidar) {
    const double x = p_lidar.x() - 1.0;
    const double y = p_lidar.y();
    const double az = std::atan2(y, x) / kDeg;
    if (x <= 0.0 || az < -50.0 || az > 50.0) return -1;
    return static_cast<int>(std::floor((az + 50.0) / 12.5));
  }
};

TEST(InputSelector, RightSectorsInSmokeAreDegradedOthersNot) {
  SmokeScene s;
  InputSelector sel(small_config(SelectorMode::kScan), s.body_from_lidar, s.body_from_radar);
  const FusionInput& out =
      sel.select(s.scan, s.radar, valid_ego(), s.split, Eigen::Isometry3d::Identity());
  const DegeneracyResult& d = out.stats.degeneracy;
  EXPECT_EQ(d.considered, 48);
  EXPECT_EQ(d.matched, 36);
  EXPECT_FLOAT_EQ(d.ratio, 0.75f);
  EXPECT_TRUE(d.lidar_usable);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(d.sectors[k].considered, 6) << k;
    EXPECT_EQ(d.sectors[k].degraded, k < 2) << k;
    EXPECT_FLOAT_EQ(d.sectors[k].ratio, k < 2 ? 0.0f : 1.0f) << k;
  }
  // Scan mode: the whole LiDAR scan, smoke included.
  EXPECT_EQ(out.mode, FusionMode::kLidar);
  EXPECT_EQ(out.size(), s.scan.size());
  EXPECT_EQ(out.stats.radar_points_added, 0u);
}

TEST(InputSelector, SectorModeReplacesDegradedSectorsWithRadarPoints) {
  SmokeScene s;
  InputSelector sel(small_config(SelectorMode::kSector), s.body_from_lidar, s.body_from_radar);
  const FusionInput& out =
      sel.select(s.scan, s.radar, valid_ego(), s.split, Eigen::Isometry3d::Identity());
  ASSERT_EQ(out.mode, FusionMode::kHybrid);

  // The LiDAR points expected: every scan point whose sector (by atan2) is not 0 or 1.
  std::size_t expect_lidar = 0;
  for (const LidarPoint& p : s.scan.points()) {
    const int k = SmokeScene::sector_of({p.x, p.y, p.z});
    if (k != 0 && k != 1) ++expect_lidar;
  }
  EXPECT_EQ(s.scan.size() - expect_lidar, s.smoke_points);  // exactly the plume
  EXPECT_EQ(out.stats.lidar_dropped_in_sectors, s.smoke_points);

  std::size_t lidar = 0, radar = 0, rear = 0;
  for (const FusionPoint& p : out.points()) {
    const int k = SmokeScene::sector_of(p.position);
    if (p.source == PointSource::kLidar) {
      ++lidar;
      EXPECT_TRUE(k != 0 && k != 1);
      if (p.position.x() < 0.0f) ++rear;
      EXPECT_TRUE(p.covariance.isZero(0.0f));
    } else {
      ++radar;
      EXPECT_TRUE(k == 0 || k == 1) << p.position.transpose();
      EXPECT_GT(p.covariance.trace(), 0.0f);
    }
  }
  EXPECT_EQ(lidar, expect_lidar);
  EXPECT_EQ(rear, s.rear_points);  // outside the radar's field of view: kept
  EXPECT_EQ(radar, 12u);
  EXPECT_EQ(out.stats.radar_points_added, 12u);
}

TEST(InputSelector, SectorModeFallsBackToRadarWhenTheScanIsBlind) {
  SmokeScene s;
  LidarScan rear_only(1000);
  for (int iy = -25; iy <= 25; ++iy)
    add_lidar(rear_only, -10.0f, 0.2f * static_cast<float>(iy), 0.0f);
  InputSelector sel(small_config(SelectorMode::kSector), s.body_from_lidar, s.body_from_radar);
  const FusionInput& out =
      sel.select(rear_only, s.radar, valid_ego(), s.split, Eigen::Isometry3d::Identity());
  EXPECT_EQ(out.mode, FusionMode::kRadar);
  EXPECT_EQ(out.size(), 48u);
  for (const FusionPoint& p : out.points()) EXPECT_EQ(p.source, PointSource::kRadar);
}

TEST(InputSelector, DynamicRemovalThroughTheChain) {
  // Radar yawed 90 deg left at the LiDAR's origin; a moving target 6 m along the radar's x is
  // at (0, 6) in the LiDAR frame, its range spread (sigma_r = 6 * 0.00215 = 0.0129 m) along the
  // LiDAR's y and its lateral spread (sigma_a = 6 sin(0.5 deg) = 0.05236 m) along the LiDAR's x.
  InputSelector sel(small_config(SelectorMode::kScan), Eigen::Isometry3d::Identity(),
                    pose(90.0, Eigen::Vector3d::Zero()));
  RadarScan radar;
  RadarSplit split;
  add_radar(radar, {6.0, 0.0, 0.0});
  mark_dynamic(split, 0);
  LidarScan scan(100);
  add_lidar(scan, 0.0f, 6.03f, 0.5f);   // 0: (0.03 / 0.0129)^2 = 5.41: removed
  add_lidar(scan, 0.0f, 6.04f, 0.5f);   // 1: 9.61: kept
  add_lidar(scan, 0.15f, 6.0f, -0.5f);  // 2: (0.15 / 0.05236)^2 = 8.21: removed
  add_lidar(scan, 0.16f, 6.0f, 0.0f);   // 3: 9.34: kept
  add_lidar(scan, 0.1f, 6.02f, 1.0f);   // 4: 3.65 + 2.40 = 6.05: removed
  add_lidar(scan, 0.5f, 6.0f, 0.0f);    // 5: far outside the gate: kept
  add_lidar(scan, 0.0f, 7.5f, 0.0f);    // 6: beyond R_thres: kept
  const FusionInput& out =
      sel.select(scan, radar, valid_ego(), split, Eigen::Isometry3d::Identity());
  EXPECT_EQ(out.mode, FusionMode::kLidar);
  std::vector<std::uint32_t> removed(out.removed().begin(), out.removed().end());
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed, (std::vector<std::uint32_t>{0, 2, 4}));
  EXPECT_EQ(out.stats.points_removed, 3u);
  EXPECT_EQ(out.stats.removal_candidates, 6u);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_FLOAT_EQ(out.points()[0].position.y(), 6.04f);
  EXPECT_EQ(out.points()[0].time_offset_ns, 1234);
  EXPECT_EQ(out.stats.dynamic_count, 1);
}

// Radar, LiDAR and body frames all one; the vehicle stands still. The scan spans 0..100 ms, so
// moving targets are carried to its middle, 50 ms. An object recedes along x at 2 m/s: at 90 ms
// (this scan's cycle) the radar sees it at 10.0 m, at 40 ms (the earlier cycle) at 9.9 m; both
// are carried to 9.92 m. Range sigma 0.00215 r (about 0.0214 m): the gate (9.21) reaches
// 3.03 sigma, 0.065 m, along x.
struct RecedingObject {
  RadarScan now, before, stale;
  RadarSplit now_split, before_split, stale_split;
  EgoVelocity standing;
  LidarScan scan{10};

  RecedingObject() {
    standing = valid_ego();
    standing.velocity.setZero();
    now.time_ns = 90'000'000;
    before.time_ns = 40'000'000;
    stale.time_ns = -500'000'000;  // 0.6 s before the scan's end
    add_radar(now, {10.0, 0.0, 0.0});
    add_radar(now, {0.0, 8.0, 0.0});  // 1: alone, in no other cycle
    add_radar(before, {9.9, 0.0, 0.0});
    add_radar(stale, {0.0, 8.0, 0.0});
    for (RadarScan* r : {&now, &before, &stale}) {
      for (std::uint16_t i = 0; i < r->count; ++i) r->points[i].radial_speed_mps = 2.0f;
    }
    mark_dynamic(now_split, 0);
    mark_dynamic(now_split, 1);
    mark_dynamic(before_split, 0);
    mark_dynamic(stale_split, 0);
    scan.start_ns = 0;
    scan.end_ns = 100'000'000;
    add_lidar(scan, 9.92f, 0.0f, 0.0f);   // 0: on the carried object: removed
    add_lidar(scan, 9.96f, 0.0f, 0.0f);   // 1: 0.04 m from it: removed
    add_lidar(scan, 9.995f, 0.0f, 0.0f);  // 2: 0.075 m: kept, though 5 mm from the raw 10.0 m
    add_lidar(scan, 0.0f, 7.92f, 0.0f);   // 3: on the lone target, carried from 8.0 m
  }
  std::vector<std::uint32_t> removed(const FusionInput& out) const {
    std::vector<std::uint32_t> r(out.removed().begin(), out.removed().end());
    std::sort(r.begin(), r.end());
    return r;
  }
};

TEST(InputSelector, EarlierCyclesConfirmAndCarryMovingTargets) {
  RecedingObject o;
  SelectorConfig c = small_config(SelectorMode::kScan);
  c.dynamic.memory_s = 0.5f;
  c.dynamic.confirm_radius_m = 0.5f;
  InputSelector sel(c, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
  const std::array<EarlierRadarCycle, 2> earlier{
      EarlierRadarCycle{&o.before, &o.standing, &o.before_split, Eigen::Isometry3d::Identity()},
      EarlierRadarCycle{&o.stale, &o.standing, &o.stale_split, Eigen::Isometry3d::Identity()}};
  const FusionInput& out =
      sel.select(o.scan, o.now, o.standing, o.now_split, Eigen::Isometry3d::Identity(), earlier);
  EXPECT_EQ(o.removed(out), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(out.stats.earlier_cycles_used, 1u);  // the stale one is past memory_s
  EXPECT_EQ(out.stats.dynamic_targets_pooled, 3u);
  EXPECT_EQ(out.stats.dynamic_targets_used, 2u);  // the lone target is not confirmed

  // An earlier cycle without a valid ego-velocity is skipped; with this scan's cycle alone
  // there is nothing to confirm against, and its targets remove as they are (the paper).
  EgoVelocity invalid;
  invalid.status = EgoVelocityStatus::kTooFewTargets;
  const std::array<EarlierRadarCycle, 1> unusable{
      EarlierRadarCycle{&o.before, &invalid, &o.before_split, Eigen::Isometry3d::Identity()}};
  const FusionInput& alone =
      sel.select(o.scan, o.now, o.standing, o.now_split, Eigen::Isometry3d::Identity(), unusable);
  EXPECT_EQ(alone.stats.earlier_cycles_used, 0u);
  EXPECT_EQ(o.removed(alone), (std::vector<std::uint32_t>{0, 1, 3}));
}

TEST(InputSelector, WithoutMemoryThisCyclesTargetsRemoveUnconfirmed) {
  RecedingObject o;
  InputSelector sel(small_config(SelectorMode::kScan), Eigen::Isometry3d::Identity(),
                    Eigen::Isometry3d::Identity());
  const std::array<EarlierRadarCycle, 1> earlier{
      EarlierRadarCycle{&o.before, &o.standing, &o.before_split, Eigen::Isometry3d::Identity()}};
  const FusionInput& out =
      sel.select(o.scan, o.now, o.standing, o.now_split, Eigen::Isometry3d::Identity(), earlier);
  // Carried to 9.92 m all the same; the lone target removes its point.
  EXPECT_EQ(o.removed(out), (std::vector<std::uint32_t>{0, 1, 3}));
  EXPECT_EQ(out.stats.earlier_cycles_used, 0u);
}

TEST(InputSelector, EarlierTargetsMoveWithTheVehicle) {
  // The earlier cycle was measured 1 m further back, the vehicle driving at 1 m/s along x then:
  // its body frame maps to the body at scan end by a 1 m shift back along x, and the object's
  // Doppler relative to the radar is 1 m/s (2 m/s over ground). Its target at 10.9 m is carried
  // to 10.92 m and lands on the object at 9.92 m.
  RecedingObject o;
  o.before.points[0].x = 10.9f;
  o.before.points[0].range_m = 10.9f;
  o.before.points[0].radial_speed_mps = 1.0f;
  EgoVelocity driving = o.standing;
  driving.velocity = Eigen::Vector3d{1.0, 0.0, 0.0};
  SelectorConfig c = small_config(SelectorMode::kScan);
  c.dynamic.memory_s = 0.5f;
  c.dynamic.confirm_radius_m = 0.5f;
  InputSelector sel(c, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
  const std::array<EarlierRadarCycle, 1> earlier{
      EarlierRadarCycle{&o.before, &driving, &o.before_split, pose(0.0, {-1.0, 0.0, 0.0})}};
  const FusionInput& out =
      sel.select(o.scan, o.now, o.standing, o.now_split, Eigen::Isometry3d::Identity(), earlier);
  EXPECT_EQ(o.removed(out), (std::vector<std::uint32_t>{0, 1}));
}

TEST(InputSelector, InvalidEgoVelocityHoldsTheDecision) {
  SmokeScene s;
  InputSelector sel(small_config(SelectorMode::kScan), s.body_from_lidar, s.body_from_radar);
  LidarScan blind(10);
  const auto motion = Eigen::Isometry3d::Identity();
  ASSERT_EQ(sel.select(blind, s.radar, valid_ego(), s.split, motion).mode, FusionMode::kRadar);
  EgoVelocity bad;
  bad.status = EgoVelocityStatus::kTooFewTargets;
  // The LiDAR is back, but without a split nothing can say so: still radar, and no points.
  const FusionInput& held = sel.select(s.scan, s.radar, bad, s.split, motion);
  EXPECT_EQ(held.mode, FusionMode::kRadar);
  EXPECT_EQ(held.size(), 0u);
  EXPECT_FALSE(held.stats.ego_valid);
  EXPECT_FALSE(held.stats.degeneracy.decided);
  EXPECT_EQ(held.stats.static_count, 0);
  // With a split again the LiDAR is judged usable and used.
  EXPECT_EQ(sel.select(s.scan, s.radar, valid_ego(), s.split, motion).mode, FusionMode::kLidar);

  // In the LiDAR state an invalid estimate removes nothing, whatever the (stale) split says.
  RadarScan radar;
  RadarSplit split;
  add_radar(radar, {10.0, 0.0, 0.0});
  mark_dynamic(split, 0);
  LidarScan scan(10);
  add_lidar(scan, 10.0f, 0.0f, 0.0f);
  InputSelector fresh(small_config(SelectorMode::kScan), Eigen::Isometry3d::Identity(),
                      Eigen::Isometry3d::Identity());
  const FusionInput& out = fresh.select(scan, radar, bad, split, motion);
  EXPECT_EQ(out.mode, FusionMode::kLidar);
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(out.stats.points_removed, 0u);
  EXPECT_EQ(fresh.select(scan, radar, valid_ego(), split, motion).size(), 0u);
}

TEST(InputSelector, ScanPastCapacityIsTruncatedAndCounted) {
  SelectorConfig c = small_config(SelectorMode::kScan);
  c.max_lidar_points = 5;
  InputSelector sel(c, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
  LidarScan scan(10);
  for (int i = 0; i < 8; ++i) add_lidar(scan, 5.0f + static_cast<float>(i), 0.0f, 0.0f);
  RadarScan radar;
  RadarSplit split;
  const FusionInput& out =
      sel.select(scan, radar, valid_ego(), split, Eigen::Isometry3d::Identity());
  EXPECT_EQ(out.size(), 5u);
  EXPECT_EQ(out.stats.lidar_points_in, 8u);
  EXPECT_EQ(out.stats.lidar_over_capacity, 3u);
}

TEST(InputSelector, RejectsBadConfig) {
  SelectorConfig c;
  c.degeneracy.usable_ratio = 1.5f;
  EXPECT_THROW(InputSelector(c, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  c = SelectorConfig{};
  c.sectors.sectors = 0;
  EXPECT_THROW(InputSelector(c, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()),
               std::invalid_argument);
  const auto rejects = [](auto change, const char* key) {
    SelectorConfig bad;
    change(bad);
    try {
      InputSelector(bad, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity());
      ADD_FAILURE() << key << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  rejects([](SelectorConfig& b) { b.degeneracy.line_of_sight_min_share = 0.0f; },
          "line_of_sight_min_share");
  rejects([](SelectorConfig& b) { b.degeneracy.line_of_sight_azimuth_window_deg = -1.0f; },
          "line_of_sight_azimuth_window_deg");
  rejects([](SelectorConfig& b) { b.degeneracy.match_rule = static_cast<MatchRule>(7); },
          "match_rule");
  rejects([](SelectorConfig& b) { b.degeneracy.range_image.ring_count = 0; }, "ring_count");
  rejects([](SelectorConfig& b) { b.dynamic.object_extent_sigma_m = -0.1f; },
          "object_extent_sigma_m");
  rejects([](SelectorConfig& b) { b.dynamic.memory_s = -1.0f; }, "memory_s");
  rejects([](SelectorConfig& b) { b.dynamic.confirm_radius_m = -1.0f; }, "confirm_radius_m");
  rejects([](SelectorConfig& b) { b.degeneracy.sector_usable_ratio = 1.0f; },
          "sector_usable_ratio");
}

}  // namespace
