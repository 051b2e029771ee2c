#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenario_files.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"
#include "tools/sim/scenario/sensor_seeds.hpp"

namespace lrodom::sim::test {
namespace {

using ::testing::HasSubstr;

using ScenarioLoader = ScenarioFiles;

TEST_F(ScenarioLoader, UnknownKeyIsAnErrorNamingItsPath) {
  const std::string path = write("s.yaml", kMinimal + "sensors:\n  lidar:\n    rmp: 600\n");
  EXPECT_THAT(load_error(path), HasSubstr("s.yaml: sensors.lidar.rmp: unknown key"));
}

TEST_F(ScenarioLoader, BadValueNamesPathValueAndAllowed) {
  const std::string path =
      write("s.yaml", kMinimal +
                          "world:\n  boxes:\n    - {xy: [0, 5], size: [1, 1, 1]}\n"
                          "    - {xy: [0, 9], size: [-1, 2, 3]}\n");
  EXPECT_THAT(load_error(path), HasSubstr("s.yaml: world.boxes[1].size: [-1, 2, 3] is not a size "
                                          "[x, y, z] (3 numbers, each 0 < value <= 10000 m)"));
  const std::string rpm = write("r.yaml", kMinimal + "sensors: {lidar: {rpm: 2000}}\n");
  EXPECT_THAT(load_error(rpm),
              HasSubstr("r.yaml: sensors.lidar.rpm: 2000 is not allowed (300..1200 rpm)"));
}

TEST_F(ScenarioLoader, MissingFileListsTheBuiltins) {
  EXPECT_THAT(load_error((dir_ / "nope.yaml").string()),
              HasSubstr("nope.yaml: no such scenario file"));
  EXPECT_THAT(load_error("no-such-builtin"), HasSubstr("built-in scenarios: carpark"));
}

TEST_F(ScenarioLoader, BaseCycleIsAnError) {
  write("a.yaml", "base: b\n" + kMinimal);
  const std::string b = write("b.yaml", "base: a\n");
  EXPECT_THAT(load_error(b), HasSubstr("makes a cycle (b.yaml -> a.yaml -> b.yaml)"));
}

TEST_F(ScenarioLoader, BadBaseIsAnError) {
  const std::string path = write("c.yaml", "base: missing\n");
  EXPECT_THAT(load_error(path),
              HasSubstr("c.yaml: base: missing is not allowed (no scenario file"));
  const std::string list = write("d.yaml", "base: [a]\n");
  EXPECT_THAT(load_error(list), HasSubstr("d.yaml: base: [a] is not allowed"));
}

TEST_F(ScenarioLoader, ChildOverridesNestedKeysAndReplacesLists) {
  write("parent.yaml", kMinimal +
                           "sensors: {lidar: {rpm: 900, range_noise_sigma_m: 0.05,"
                           " deleted: [{start_s: 10, end_s: 20}, {start_s: 30, end_s: 40}]}}\n");
  const std::string child = write("child.yaml",
                                  "base: parent\nsensors:\n  lidar:\n    rpm: 1200\n"
                                  "    deleted: [{start_s: 12, end_s: 14}]\n");
  const auto s = load_scenario(child);
  EXPECT_EQ(s->lidar.sim.rpm, 1200.0);                // overridden
  EXPECT_EQ(s->lidar.sim.range_noise_sigma_m, 0.05);  // inherited from the parent
  ASSERT_EQ(s->lidar.deleted.size(), 1u);             // the child's list, whole
  EXPECT_EQ(s->lidar.deleted[0].begin_ns - s->start_ns, 12'000'000'000);
  EXPECT_EQ(s->lidar.deleted[0].end_ns - s->start_ns, 14'000'000'000);
  EXPECT_EQ(s->resolved_yaml.find("base:"), std::string::npos);
}

TEST_F(ScenarioLoader, HexBaseIdIsAccepted) {
  const auto s = load_scenario(write("s.yaml", kMinimal + "sensors: {radar: {base_id: 0x3A0}}\n"));
  EXPECT_EQ(s->radar.config.base_id, 0x3A0u);
}

TEST_F(ScenarioLoader, ImuIdInsideTheRadarRangeIsAnError) {
  const std::string path =
      write("s.yaml", kMinimal + "sensors: {imu: {ids: {quaternion: 0x410}}}\n");
  EXPECT_THAT(load_error(path), HasSubstr("sensors.imu.ids.quaternion: 0x410 is not allowed"));
}

TEST_F(ScenarioLoader, SensorLimitsAreCheckedAtLoad) {
  // The VLP-16's 16-bit field of 2 mm steps carries 131.07 m at most.
  EXPECT_THAT(load_error(write("r.yaml", kMinimal + "sensors: {lidar: {max_range_m: 150}}\n")),
              HasSubstr("sensors.lidar.max_range_m: 150 is not allowed"));
  // 10 kHz / 300 Hz is not a whole number of 100 us ticks.
  EXPECT_THAT(load_error(write("i.yaml", kMinimal + "sensors: {imu: {rate_hz: 300}}\n")),
              HasSubstr("sensors.imu.rate_hz: 300 is not allowed (10 kHz divided by"));
  EXPECT_EQ(load_error(write("ok.yaml", kMinimal + "sensors: {imu: {rate_hz: 400}}\n")), "");
  // A locked GPS disciplines the LiDAR's clock, so a free-running offset contradicts it.
  EXPECT_THAT(load_error(write("g.yaml", kMinimal + "sensors: {lidar: {gps: true}}\n")),
              HasSubstr("sensors.lidar.clock: offset_ms and drift_ppm must be 0 with gps: true"));
  EXPECT_EQ(
      load_error(write("g0.yaml", kMinimal + "sensors: {lidar: {gps: true, clock: {offset_ms: 0, "
                                             "drift_ppm: 0}}}\n")),
      "");
}

TEST_F(ScenarioLoader, ABusTheSensorsOverloadIsAnError) {
  // 128 targets at 20 Hz: 259 frames of at most 135 bits, 699.3 kbit/s; a 2 kHz IMU sends 6
  // frames (4, 2, 4, 8, 6, 6 bytes: 95, 75, 95, 135, 115, 115 bits at worst) 2000 times a
  // second, 1.26 Mbit/s. Together 196 % of 1 Mbit/s; at 400 Hz, 95 %, which fits.
  const std::string path = write("b.yaml", kMinimal + "sensors: {imu: {rate_hz: 2000}}\n");
  EXPECT_THAT(load_error(path), HasSubstr("the radar (699300 bit/s) and the IMU (1260000 bit/s) "
                                          "need 196 % of the bus"));
}

TEST_F(ScenarioLoader, CornersCloseTogetherStillMakeAPath) {
  // Two 90 degree corners 1 m apart with a 4 m radius: both arcs shrink to meet halfway along
  // the short segment, where a point would repeat.
  const auto s =
      load_scenario(write("c.yaml",
                          "trajectory:\n  waypoints: [[0, 0], [30, 0], [30, 1], [0, 1.5]]\n"
                          "  corner_radius_m: 4\n"));
  EXPECT_GT(s->trajectory.length_m(), 60.0);
  EXPECT_LT(s->trajectory.length_m(), 61.5);
}

TEST_F(ScenarioLoader, ResolvedYamlLoadsToItself) {
  const auto first = load_scenario(write("s.yaml", kMinimal + "description: a test\n"));
  const auto second = load_scenario(write("resolved.yaml", first->resolved_yaml));
  EXPECT_EQ(second->resolved_yaml, first->resolved_yaml);
  EXPECT_THAT(first->resolved_yaml, HasSubstr("rpm: 600"));  // defaults are written out
  EXPECT_THAT(first->resolved_yaml, HasSubstr("name: s\n"));
}

TEST_F(ScenarioLoader, OverridesShowInTheResolvedYaml) {
  const auto s = load_scenario(write("s.yaml", kMinimal + "seed: 5\n"),
                               ScenarioOverrides{.seed = 77, .duration_s = 12.5});
  EXPECT_EQ(s->seed, 77u);
  EXPECT_EQ(s->end_ns - s->start_ns, 12'500'000'000);
  EXPECT_THAT(s->resolved_yaml, HasSubstr("seed: 77\n"));
  EXPECT_THAT(s->resolved_yaml, HasSubstr("duration_s: 12.5\n"));
}

TEST_F(ScenarioLoader, DefaultDurationIsTheTrajectorys) {
  const auto s = load_scenario(write("s.yaml", kMinimal));
  // 5 s + 5 s standstill, 3 s ramps covering 1.5 m each at half speed, 47 m cruise at 1 m/s.
  EXPECT_NEAR(core::to_seconds(s->end_ns - s->start_ns), 5 + 5 + 3 + 3 + 47.0, 1e-6);
  EXPECT_THAT(s->resolved_yaml, HasSubstr("duration_s: 63\n"));
}

TEST_F(ScenarioLoader, SensorSeedsAreDerivedAndDistinct) {
  const auto s = load_scenario(write("s.yaml", kMinimal + "seed: 42\n"));
  EXPECT_EQ(s->lidar.sim.seed, derive_seed(42, SeedStream::kLidar));
  EXPECT_NE(s->lidar.sim.seed, s->radar.config.seed);
  EXPECT_NE(s->radar.config.seed, s->imu.config.seed);
  EXPECT_NE(s->lidar.sim.seed, s->imu.config.seed);
  EXPECT_NE(s->lidar.sim.seed, 42u);
  // splitmix64's published first output for state 0 (the reference implementation's test value).
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFull);
}

TEST_F(ScenarioLoader, StartUnixSecondsSetEveryStartTime) {
  const auto s = load_scenario(write("s.yaml", kMinimal + "start_unix_s: 1700000000\n"));
  constexpr core::TimeNs kStart = 1'700'000'000'000'000'000;
  EXPECT_EQ(s->start_ns, kStart);
  EXPECT_EQ(s->trajectory.start_ns(), kStart);
  EXPECT_EQ(s->lidar.sim.start_ns, kStart);
  EXPECT_EQ(s->lidar.sim.clock.reference_ns, kStart);
  EXPECT_EQ(s->imu.clock.reference_ns, kStart);
  EXPECT_EQ(s->radar.clock.reference_ns, kStart);
  // The default clocks are free-running ones: offset and drift both non-zero (LiDAR, IMU).
  EXPECT_EQ(s->lidar.sim.clock.offset_ns, 1'700'000);
  EXPECT_EQ(s->imu.clock.offset_ns, -3'100'000);
  EXPECT_EQ(s->radar.clock.drift_ppm, 25.0);
}

TEST_F(ScenarioLoader, ExtrinsicRpyIsRollPitchYawAboutBodyAxes) {
  const auto s = load_scenario(write(
      "s.yaml",
      kMinimal + "sensors: {lidar: {extrinsic: {translation: [1, 2, 3], rpy_deg: [0, 0, 90]}}}\n"));
  const Eigen::Vector3d x_in_body = s->lidar.body_from_lidar * Eigen::Vector3d::UnitX();
  EXPECT_TRUE(x_in_body.isApprox(Eigen::Vector3d(1, 3, 3), 1e-12));
  // The default radar is pitched up: its boresight rises.
  const Eigen::Vector3d boresight =
      s->radar.config.radar_in_body.linear() * Eigen::Vector3d::UnitX();
  EXPECT_GT(boresight.z(), 0.0);
}

}  // namespace
}  // namespace lrodom::sim::test
