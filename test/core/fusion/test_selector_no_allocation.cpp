// select() allocates nothing once the selector is built: this binary replaces the global
// operator new to count calls over 500 steady-state cycles on a VLP-16-sized scan (29,000
// points) with 128 radar targets and 9 earlier cycles, in both modes and with both match rules,
// through every output mode.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "core/fusion/body_motion.hpp"
#include "core/fusion/input_selector.hpp"
#include "test/core/fusion/synthetic_scene.hpp"
#include "test/support/counting_operator_new.hpp"

namespace {

namespace core = lrodom::core;
namespace t = lrodom::test;

TEST(SelectorAllocation, NoneOver500Cycles) {
  const t::Scene scene;
  core::LidarScan full(30000);
  t::vlp16_scan(scene, 1813, full);
  ASSERT_GT(full.size(), 28000u);
  // Smoke in the radar's rightmost sector.
  core::LidarScan smoke(30000);
  for (const auto& p : full.points()) {
    const bool hidden = t::hidden_by_smoke(p);
    if (!hidden) smoke.grow(1)[0] = p;
  }
  smoke.start_ns = full.start_ns;
  smoke.end_ns = full.end_ns;
  core::LidarScan blind(30000);
  blind.start_ns = full.start_ns;
  blind.end_ns = full.end_ns;

  core::RadarScan radar;
  core::RadarSplit split;
  core::EgoVelocity ego;
  t::radar_targets(scene, 128, 3, radar, split, ego);
  // Earlier cycles, 50 ms apart, with the same targets: they confirm the moving ones.
  std::array<core::RadarScan, 9> earlier_scans;
  std::array<core::EarlierRadarCycle, 9> earlier;
  for (std::size_t i = 0; i < earlier_scans.size(); ++i) {
    earlier_scans[i] = radar;
    earlier_scans[i].time_ns = radar.time_ns - 50'000'000 * static_cast<core::TimeNs>(i + 1);
    earlier[i] = {&earlier_scans[i], &ego, &split, Eigen::Isometry3d::Identity()};
  }
  std::array<core::ImuSample, 60> imu{};
  for (std::size_t i = 0; i < imu.size(); ++i) {
    imu[i].time_ns = full.start_ns - 50'000'000 + static_cast<core::TimeNs>(i) * 5'000'000;
    imu[i].gyro_radps = {0.0, 0.0, 0.1};
  }

  core::SelectorConfig scan_cfg;
  scan_cfg.degeneracy.match_rule = core::MatchRule::kNearest;
  // Switch at once, so the 4-scan cycle below goes through every output mode.
  scan_cfg.degeneracy.hysteresis_scans = 0;
  core::SelectorConfig sector_cfg = scan_cfg;
  sector_cfg.mode = core::SelectorMode::kSector;
  core::SelectorConfig scan_los_cfg = scan_cfg;
  scan_los_cfg.degeneracy.match_rule = core::MatchRule::kLineOfSight;
  core::SelectorConfig sector_los_cfg = sector_cfg;
  sector_los_cfg.degeneracy.match_rule = core::MatchRule::kLineOfSight;
  core::InputSelector by_scan(scan_cfg, t::body_from_lidar(), t::body_from_radar());
  core::InputSelector by_sector(sector_cfg, t::body_from_lidar(), t::body_from_radar());
  core::InputSelector by_scan_los(scan_los_cfg, t::body_from_lidar(), t::body_from_radar());
  core::InputSelector by_sector_los(sector_los_cfg, t::body_from_lidar(), t::body_from_radar());
  const core::LidarScan* scans[] = {&full, &smoke, &full, &blind};

  std::array<int, 3> modes{};
  std::array<int, 3> los_modes{};
  const auto cycle = [&](int k) {
    const core::LidarScan& s = *scans[k % 4];
    const Eigen::Isometry3d motion =
        core::body_motion_between(imu, radar.time_ns, s.end_ns, Eigen::Vector3d{8.0, 0.0, 0.0});
    const auto& a = by_scan.select(s, radar, ego, split, motion, earlier);
    const auto& b = by_sector.select(s, radar, ego, split, motion, earlier);
    ++modes[static_cast<std::size_t>(a.mode)];
    ++modes[static_cast<std::size_t>(b.mode)];
    const auto& c = by_scan_los.select(s, radar, ego, split, motion, earlier);
    const auto& d = by_sector_los.select(s, radar, ego, split, motion, earlier);
    ++los_modes[static_cast<std::size_t>(c.mode)];
    ++los_modes[static_cast<std::size_t>(d.mode)];
  };
  for (int k = 0; k < 8; ++k) cycle(k);  // warm-up
  modes = {};
  los_modes = {};
  const std::uint64_t before = lrodom::test::allocations();
  for (int k = 0; k < 500; ++k) cycle(k);
  const std::uint64_t after = lrodom::test::allocations();
  EXPECT_EQ(after - before, 0u);
  EXPECT_GT(before, 0u);  // the counter does count: building the scene allocated
  // Every output mode was exercised.
  EXPECT_GT(modes[static_cast<std::size_t>(core::FusionMode::kLidar)], 0);
  EXPECT_GT(modes[static_cast<std::size_t>(core::FusionMode::kRadar)], 0);
  EXPECT_GT(modes[static_cast<std::size_t>(core::FusionMode::kHybrid)], 0);
  for (const int m : los_modes) EXPECT_GT(m, 0);
  EXPECT_GT(by_scan.output().stats.dynamic_count, 30);
  // The earlier cycles were in use (the loop ended on a blind scan, which removes nothing).
  cycle(0);
  EXPECT_EQ(by_scan.output().stats.earlier_cycles_used, 9u);
  EXPECT_GT(by_scan.output().stats.dynamic_targets_used, 30u);
  EXPECT_GT(by_scan.output().stats.points_removed, 0u);
}

}  // namespace
