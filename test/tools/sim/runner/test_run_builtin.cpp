// A built-in scenario through the loader and the runner: its scenario.yaml repeats the run byte
// for byte, and its lrodomd.yaml describes the sensors the loader set up.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::sim {
namespace {

using namespace test;  // NOLINT: this directory's fixture

TEST(RunBuiltin, ScenarioYamlRepeatsTheRunByteForByte) {
  ScenarioOverrides overrides;
  overrides.seed = 3;
  overrides.duration_s = 1.5;
  const auto first = load_scenario("smoke-partial", overrides);
  const RunDir a(*first);
  // The resolved file alone, under another name and directory, gives the same run.
  const std::string copy = a.path() + "-again.yaml";
  std::filesystem::copy_file(a.file("scenario.yaml"), copy);
  const auto again = load_scenario(copy);
  std::filesystem::remove(copy);
  const RunDir b(*again);
  for (const char* f :
       {"lidar.pcap", "can.log", "groundtruth.tum", "labels/lidar_scans.csv",
        "labels/radar_targets.csv", "labels/objects.csv", "lrodomd.yaml", "scenario.yaml"}) {
    const std::string bytes = slurp(a.file(f));
    EXPECT_FALSE(bytes.empty()) << f;
    EXPECT_EQ(bytes, slurp(b.file(f))) << f;
  }
  // 1.5 s at 753.5 packets/s.
  EXPECT_NEAR(static_cast<double>(a.summary().lidar.data_packets), 1.5 / 1327.104e-6, 2.0);
  // The default radar clock runs 25 ppm fast from the start: cycle 30 falls at 1.5 s / 1.000025,
  // inside. The IMU's runs 3.1 ms behind: 300 samples, the first 3.1 ms after the start.
  EXPECT_EQ(a.summary().can.radar_cycles, 31u);
  EXPECT_EQ(a.summary().can.imu_samples, 300u);
}

}  // namespace
}  // namespace lrodom::sim
