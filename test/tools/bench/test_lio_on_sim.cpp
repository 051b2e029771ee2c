// The whole odometry pipeline on a simulated minute of the `carpark` scenario, decoded by the
// project's drivers and graded against the simulator's ground truth (APE after SE(3)
// alignment): clean LiDAR, and the LiDAR deleted for 15 s, where the radar-aided filter must
// hold on and LiDAR + IMU alone must not. Its own binary: it replaces the global operator new
// and counts the allocations of every scan after warm-up, over more than 500 scans.

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "test/support/counting_operator_new.hpp"
#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/bench/lio_bench.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::bench {
namespace {

using sim::test::RunDir;

constexpr double kMinute = 60.0;

std::uint64_t allocations() { return lrodom::test::allocations(); }

// `carpark`, its first minute: 5 s standing, then about 54 m along the south lane and round the
// first corner; pedestrians and the car as in the full run.
std::unique_ptr<sim::Scenario> minute_of_carpark(bool delete_lidar) {
  auto s = sim::load_scenario("carpark", {.seed = 7, .duration_s = kMinute});
  if (delete_lidar) {
    // 15 s without the LiDAR, from 30 s: through the corner, where drift shows most.
    s->lidar.deleted.push_back(
        {s->start_ns + 30 * core::kNsPerSec, s->start_ns + 45 * core::kNsPerSec});
  }
  return s;
}

LioFigures run(const sim::Scenario& s, const RunDir& dir, core::OdometryMethod method) {
  core::PipelineConfig config;
  config.method = method;
  return evaluate_lio(s, dir.path(), config, "", allocations);
}

// Each run is simulated on first use, once per process (ctest runs each test in its own).
struct SimulatedMinute {
  std::unique_ptr<sim::Scenario> scenario;
  std::unique_ptr<RunDir> run;
};

const SimulatedMinute& minute(bool delete_lidar) {
  static SimulatedMinute runs[2];
  SimulatedMinute& m = runs[delete_lidar ? 1 : 0];
  if (!m.run) {
    m.scenario = minute_of_carpark(delete_lidar);
    m.run = std::make_unique<RunDir>(*m.scenario);
  }
  return m;
}

TEST(LioOnSim, FusionFollowsTheGroundTruthWithoutAllocating) {
  const SimulatedMinute& clean = minute(false);
  const LioFigures f = run(*clean.scenario, *clean.run, core::OdometryMethod::kFusion);
  EXPECT_GE(f.scans, 590u);
  ASSERT_TRUE(f.eval.has_value());
  EXPECT_GE(f.eval->matched_poses, 580u);
  EXPECT_GT(f.eval->distance_m, 45.0);
  EXPECT_LT(f.eval->ape_translation_m.rmse, 0.3);  // the target for clean LiDAR
  EXPECT_EQ(f.scans_rejected, 0u);
  EXPECT_EQ(f.scans_lidar, f.scans);  // no smoke: the selector keeps the LiDAR
  // Counted over every scan after the first 10: more than 500.
  EXPECT_EQ(f.allocations_per_scan, 0.0);
}

TEST(LioOnSim, LidarAloneFollowsCleanLidarToo) {
  const SimulatedMinute& clean = minute(false);
  const LioFigures f = run(*clean.scenario, *clean.run, core::OdometryMethod::kLidar);
  ASSERT_TRUE(f.eval.has_value());
  EXPECT_LT(f.eval->ape_translation_m.rmse, 0.3);
  EXPECT_EQ(f.allocations_per_scan, 0.0);
}

TEST(LioOnSim, RecordedCapturesRunFromTheirSensorConfiguration) {
  // The same run through the recorded-run entry point: the sensors from the lrodomd.yaml the
  // simulator wrote, the ground truth from its file. The estimate is stamped on the captures'
  // clock, 1.7 ms from the truth's at this walking pace: a few millimetres.
  const RunDir& run = *minute(false).run;
  LioCaptureOptions options;
  options.config = run.file("lrodomd.yaml");
  options.pcap = run.file("lidar.pcap");
  options.candump = run.file("can.log");
  options.groundtruth = run.file("groundtruth.tum");
  const LioFigures f = run_lio_on_captures(options, allocations);
  ASSERT_TRUE(f.eval.has_value());
  EXPECT_GE(f.scans, 590u);
  EXPECT_LT(f.eval->ape_translation_m.rmse, 0.3);
  EXPECT_EQ(f.allocations_per_scan, 0.0);
}

TEST(LioOnSim, RadarCarriesTheFilterThroughALidarGap) {
  const SimulatedMinute& gap = minute(true);
  const LioFigures fusion = run(*gap.scenario, *gap.run, core::OdometryMethod::kFusion);
  const LioFigures lidar = run(*gap.scenario, *gap.run, core::OdometryMethod::kLidar);
  ASSERT_TRUE(fusion.eval.has_value());
  ASSERT_TRUE(lidar.eval.has_value());
  // 150 scans fewer than the clean run.
  EXPECT_LT(fusion.scans, 460u);
  EXPECT_LT(fusion.eval->ape_translation_m.rmse, 1.0);  // the target
  // The IMU alone for 15 s drifts by metres.
  EXPECT_GT(lidar.eval->ape_translation_m.rmse, 3.0 * fusion.eval->ape_translation_m.rmse);
  EXPECT_EQ(fusion.allocations_per_scan, 0.0);
}

}  // namespace
}  // namespace lrodom::bench
