// The odometry at road speed where the LiDAR is degenerate: the first 45 s of `tunnel` (the
// portal, the 271 m straight at 12-15 m/s, braking into the curve) and of `tunnel-smoke` (17 s
// of it in a dense slug), decoded by the project's drivers and graded against the simulator's
// ground truth (APE after SE(3) alignment). The Doppler must carry the tunnel's axis, which the
// walls leave to a few fixtures, and the whole pose through the smoke.

#include <gtest/gtest.h>

#include <cstdio>

#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/bench/lio_bench.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::bench {
namespace {

LioFigures run(const sim::Scenario& s, const sim::test::RunDir& dir, core::OdometryMethod method,
               bool radar_velocity) {
  core::PipelineConfig config;
  config.method = method;
  config.lio.use_radar_velocity = radar_velocity;
  return evaluate_lio(s, dir.path(), config, "", nullptr);
}

TEST(LioInTunnel, TheDopplerCarriesTheAxisTheLidarCannotSee) {
  const auto s = sim::load_scenario("tunnel", {.seed = 7, .duration_s = 45.0});
  const sim::test::RunDir dir(*s);
  const LioFigures fusion = run(*s, dir, core::OdometryMethod::kFusion, true);
  const LioFigures lidar = run(*s, dir, core::OdometryMethod::kLidar, false);
  const LioFigures no_doppler = run(*s, dir, core::OdometryMethod::kFusion, false);
  ASSERT_TRUE(fusion.eval && lidar.eval && no_doppler.eval);
  std::printf("APE RMSE: fusion %.3f m (drift %.2f %%), LiDAR + IMU %.3f m, no Doppler %.3f m\n",
              fusion.eval->ape_translation_m.rmse, fusion.eval->drift_percent,
              lidar.eval->ape_translation_m.rmse, no_doppler.eval->ape_translation_m.rmse);
  EXPECT_GT(fusion.eval->distance_m, 380.0);
  // The targets: at most half of LiDAR + IMU's APE, drift at most 1 %, never worse than
  // fusion without the Doppler update.
  EXPECT_LT(fusion.eval->ape_translation_m.rmse, 0.5 * lidar.eval->ape_translation_m.rmse);
  EXPECT_LT(fusion.eval->drift_percent, 1.0);
  EXPECT_LT(fusion.eval->ape_translation_m.rmse, no_doppler.eval->ape_translation_m.rmse);
  // A LiDAR + IMU user is told: most scans inside the tunnel report the undetermined axis.
  EXPECT_GT(lidar.scans_degenerate, 100u);
  EXPECT_EQ(fusion.scans_lidar, fusion.scans);  // clean air: the selector keeps the LiDAR
}

TEST(LioInTunnel, TheRadarCarriesTheOdometryThroughASmokeSlug) {
  const auto s = sim::load_scenario("tunnel-smoke", {.seed = 7, .duration_s = 45.0});
  const sim::test::RunDir dir(*s);
  const LioFigures fusion = run(*s, dir, core::OdometryMethod::kFusion, true);
  const LioFigures lidar = run(*s, dir, core::OdometryMethod::kLidar, false);
  ASSERT_TRUE(fusion.eval && lidar.eval);
  std::printf("APE RMSE: fusion %.3f m (drift %.2f %%), LiDAR + IMU %.3f m (drift %.2f %%)\n",
              fusion.eval->ape_translation_m.rmse, fusion.eval->drift_percent,
              lidar.eval->ape_translation_m.rmse, lidar.eval->drift_percent);
  // The targets: fusion drift at most 1.5 %; LiDAR + IMU alone fails or drifts far.
  EXPECT_LT(fusion.eval->drift_percent, 1.5);
  EXPECT_GT(lidar.eval->drift_percent, 10.0);
  // 17 s of dense smoke at 10 scans/s: most of those scans go to the radar.
  EXPECT_GT(fusion.scans_radar, 120u);
}

}  // namespace
}  // namespace lrodom::bench
