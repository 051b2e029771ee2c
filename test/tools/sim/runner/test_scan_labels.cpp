// The scan labeller on hand-made ray truth: where the wrap cuts scans, and which sectors a ray
// counts in.

#include <gtest/gtest.h>

#include <array>

#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/sim/runner/scan_labels.hpp"

namespace lrodom::sim {
namespace {

using namespace test;  // NOLINT: this directory's fixture

// At 600 rpm the head turns 3.6 deg per ms from azimuth 0 at t = 0.
core::TimeNs at_azimuth(double deg) { return std::llround(deg / 3600.0 * 1e9); }

RayTruth ray(double azimuth_deg, float distance, SmokeFate smoke) {
  return {at_azimuth(azimuth_deg), RayOutcome::kReturned, distance, 1, smoke};
}

TEST(ScanLabeler, RaysCountInTheLidarAndRadarSectorsTheyPointAt) {
  const World world(std::nullopt, {});
  TrajectoryConfig tc;
  tc.waypoints = {{0, 0, 0}, {10, 0, 0}};
  const Trajectory trajectory(tc);
  LidarSimConfig config;  // 600 rpm, azimuth 0 at t = 0
  const LidarSimulator lidar(world, trajectory, Eigen::Isometry3d::Identity(), config);

  const std::string dir = make_run_dir();
  {
    TextOutput out(dir + "/scans.csv");
    // Radar frame = LiDAR frame, +-50 deg: 8 sectors of 12.5 deg from the right (-50 deg).
    ScanLabeler labeler(out, Eigen::Isometry3d::Identity(), 50.0 * kDegToRad);
    // Record i fires laser i % 16; its elevation does not move a ray between azimuth sectors.
    // Velodyne azimuth counts clockwise: 10 deg is 10 deg to the right, radar azimuth -10 deg,
    // sector 3 ([-12.5, 0)); 350 deg is radar +10 deg, sector 4; 100 deg is outside the radar's
    // view, in LiDAR sector 2 ([90, 135)).
    const std::array<RayTruth, 5> first = {ray(0.0, 0.0f, SmokeFate::kClear),  // sky
                                           ray(10.0, 5.0f, SmokeFate::kLost),
                                           ray(100.0, 5.0f, SmokeFate::kEarlyReturn),
                                           ray(200.0, 0.0f, SmokeFate::kLost),  // no surface
                                           ray(350.0, 5.0f, SmokeFate::kClear)};
    labeler.add_packet(lidar, first, false);
    // The next turn: the azimuth wraps, the first scan closes.
    const std::array<RayTruth, 1> second = {
        {{at_azimuth(365.0), RayOutcome::kNoSurface, 0.0f, 0, SmokeFate::kClear}}};
    labeler.add_packet(lidar, second, true);
    labeler.finish();
    EXPECT_EQ(labeler.scans(), 2u);
    EXPECT_EQ(labeler.degraded_scans(), 1u);
    out.close();
  }
  const Csv scans(dir + "/scans.csv");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans.integer(0, "partial"), 0);  // starts at azimuth 0: a whole turn
  EXPECT_EQ(scans.integer(0, "rays"), 5);
  EXPECT_EQ(scans.integer(0, "surface_rays"), 3);
  EXPECT_EQ(scans.integer(0, "smoke_lost"), 1);
  EXPECT_EQ(scans.integer(0, "smoke_returns"), 1);
  EXPECT_EQ(scans.integer(0, "degraded"), 1);  // 2 of 3 surface rays
  EXPECT_DOUBLE_EQ(scans.number(0, "sector0"), 1.0);
  EXPECT_DOUBLE_EQ(scans.number(0, "sector2"), 1.0);
  EXPECT_DOUBLE_EQ(scans.number(0, "sector7"), 0.0);
  EXPECT_DOUBLE_EQ(scans.number(0, "radar_sector3"), 1.0);
  EXPECT_DOUBLE_EQ(scans.number(0, "radar_sector4"), 0.0);
  for (int s : {0, 1, 2, 5, 6, 7}) {
    EXPECT_DOUBLE_EQ(scans.number(0, "radar_sector" + std::to_string(s)), 0.0) << s;
  }
  EXPECT_EQ(scans.integer(1, "partial"), 1);
  EXPECT_EQ(scans.integer(1, "deleted_rays"), 1);
}

}  // namespace
}  // namespace lrodom::sim
