// lrodomd.yaml's odometry: section: absent keys are core's defaults, written keys reach their
// fields (units converted as the key names say), and bad values are refused with their path.

#include <gtest/gtest.h>

#include <numbers>

#include "test/daemon/config/config_text.hpp"
#include "test/support/has_text.hpp"

namespace lrodom::daemon {
namespace {

using test::error_of;
using test::kSimulatorSensors;

using lrodom::test::has;

core::PipelineConfig odometry(const std::string& section) {
  return parse_config(kSimulatorSensors + "odometry:\n" + section, "test.yaml").odometry;
}

TEST(OdometryConfig, AbsentKeysAreCoresDefaults) {
  const core::PipelineConfig loaded = parse_config(kSimulatorSensors, "test.yaml").odometry;
  const core::PipelineConfig d;
  EXPECT_EQ(loaded.method, d.method);
  EXPECT_EQ(loaded.feed_lag_ns, d.feed_lag_ns);
  EXPECT_EQ(loaded.max_radar_age_ns, d.max_radar_age_ns);
  EXPECT_EQ(loaded.ego_velocity.inlier_threshold_mps, d.ego_velocity.inlier_threshold_mps);
  EXPECT_DOUBLE_EQ(loaded.ego_velocity.gate.max_abs_azimuth_rad,
                   d.ego_velocity.gate.max_abs_azimuth_rad);
  EXPECT_EQ(loaded.ego_velocity.max_sigma_mps, d.ego_velocity.max_sigma_mps);
  EXPECT_EQ(loaded.selector.mode, d.selector.mode);
  EXPECT_EQ(loaded.selector.degeneracy.match_rule, d.selector.degeneracy.match_rule);
  EXPECT_EQ(loaded.selector.degeneracy.hysteresis_scans, d.selector.degeneracy.hysteresis_scans);
  EXPECT_EQ(loaded.selector.dynamic.memory_s, d.selector.dynamic.memory_s);
  EXPECT_DOUBLE_EQ(loaded.selector.sectors.half_fov_rad, d.selector.sectors.half_fov_rad);
  EXPECT_EQ(loaded.lio.map.voxel_size_m, d.lio.map.voxel_size_m);
  EXPECT_EQ(loaded.lio.max_iterations, d.lio.max_iterations);
  EXPECT_EQ(loaded.lio.radar_velocity_gate_sq, d.lio.radar_velocity_gate_sq);
  EXPECT_EQ(loaded.lio.localizability.min_localizability,
            d.lio.localizability.min_localizability);
  EXPECT_EQ(loaded.lio.degeneracy_aware, d.lio.degeneracy_aware);
  EXPECT_EQ(loaded.lio.pose_history, d.lio.pose_history);
}

TEST(OdometryConfig, WrittenKeysReachTheirFields) {
  const core::PipelineConfig c = odometry(R"(  method: lidar
  feed_lag_s: 0.25
  ego_velocity:
    gate: {max_abs_azimuth_deg: 45}
    max_sigma_mps: [0.1, 0.2, 0.3]
    seed: 7
  selector:
    mode: sector
    degeneracy: {match_rule: nearest, scan_decision: pooled_ratio, hysteresis_scans: 0}
    sectors: {count: 4, half_fov_deg: 30}
  lio:
    map: {voxel_size_m: 0.8, min_point_spacing_m: 0.4}
    max_iterations: 6
    use_radar_velocity: false
    localizability: {min_localizability: 35}
)");
  EXPECT_EQ(c.method, core::OdometryMethod::kLidar);
  EXPECT_EQ(c.feed_lag_ns, 250'000'000);
  EXPECT_DOUBLE_EQ(c.ego_velocity.gate.max_abs_azimuth_rad, std::numbers::pi / 4.0);
  EXPECT_EQ(c.ego_velocity.max_sigma_mps, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(c.ego_velocity.seed, 7u);
  EXPECT_EQ(c.selector.mode, core::SelectorMode::kSector);
  EXPECT_EQ(c.selector.degeneracy.match_rule, core::MatchRule::kNearest);
  EXPECT_EQ(c.selector.degeneracy.scan_decision, core::ScanDecision::kPooledRatio);
  EXPECT_EQ(c.selector.degeneracy.hysteresis_scans, 0);
  EXPECT_EQ(c.selector.sectors.sectors, 4);
  EXPECT_DOUBLE_EQ(c.selector.sectors.half_fov_rad, std::numbers::pi / 6.0);
  EXPECT_EQ(c.lio.map.voxel_size_m, 0.8f);
  EXPECT_EQ(c.lio.map.min_point_spacing_m, 0.4f);
  EXPECT_EQ(c.lio.max_iterations, 6);
  EXPECT_FALSE(c.lio.use_radar_velocity);
  EXPECT_EQ(c.lio.localizability.min_localizability, 35.0);
}

TEST(OdometryConfig, BadValuesNameTheirPath) {
  EXPECT_PRED2(has, error_of(kSimulatorSensors + "odometry: {method: slam}\n"),
               "odometry.method: slam is not allowed (fusion, lidar, radar)");
  EXPECT_PRED2(has, error_of(kSimulatorSensors + "odometry: {lio: {max_iterations: 0}}\n"),
               "odometry.lio.max_iterations: 0 is not allowed (an integer 1..20");
  EXPECT_PRED2(has, error_of(kSimulatorSensors + "odometry: {lio: {mapp: {}}}\n"),
               "odometry.lio.mapp: unknown key");
  EXPECT_PRED2(has,
               error_of(kSimulatorSensors +
                        "odometry: {lio: {map: {voxel_size_m: 0.3, min_point_spacing_m: 0.5}}}\n"),
               "odometry.lio.map.min_point_spacing_m: 0.5 is not allowed (at most voxel_size_m)");
  EXPECT_PRED2(has,
               error_of(kSimulatorSensors + "odometry: {ego_velocity: {outlier_probability: 0.9}}\n"),
               "odometry.ego_velocity.outlier_probability: 0.9 is not allowed (with "
               "success_probability 0.9999 it asks for more than 1000 RANSAC iterations)");
  EXPECT_PRED2(has,
               error_of(kSimulatorSensors +
                        "odometry: {ego_velocity: {gate: {min_range_m: 5, max_range_m: 2}}}\n"),
               "odometry.ego_velocity.gate.max_range_m: 2 is not allowed (above min_range_m)");
  EXPECT_PRED2(has, error_of(kSimulatorSensors + "odometry: {selector: {sectors: {count: 17}}}\n"),
               "odometry.selector.sectors.count: 17 is not allowed (an integer 1..16");
  EXPECT_PRED2(has, error_of(kSimulatorSensors + "odometry: {feed_lag_s: -0.1}\n"),
               "odometry.feed_lag_s: -0.1 is not allowed (0..5 s)");
  EXPECT_PRED2(has, error_of(kSimulatorSensors + "odometry: {lio: {degeneracy_aware: 1}}\n"),
               "odometry.lio.degeneracy_aware: 1 is not allowed (true or false)");
}

}  // namespace
}  // namespace lrodom::daemon
