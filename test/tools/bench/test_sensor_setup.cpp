// The sensors' configuration read back from what lrodom-sim writes beside its captures
// (lrodomd.yaml) against the scenario it came from, and the loader's errors.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/bench/sensor_setup.hpp"

namespace lrodom::bench {
namespace {

using sim::test::RunDir;

TEST(SensorSetup, ReadsWhatTheSimulatorWrites) {
  const auto scenario = sim::test::make_check_scenario(3);
  const RunDir run(*scenario);
  const SensorSetup s = load_sensor_setup(run.file("lrodomd.yaml"));
  EXPECT_EQ(s.replay.lidar_port, scenario->lidar.data_destination.port);
  EXPECT_EQ(s.replay.can_interface, scenario->can_interface);
  EXPECT_EQ(s.replay.radar.base_id, scenario->radar.config.base_id);
  EXPECT_EQ(s.replay.radar.latency_ns, scenario->radar.config.frame_ready_delay_ns);
  EXPECT_EQ(s.replay.imu.latency_ns, scenario->imu.frame_ready_delay_ns);
  EXPECT_EQ(s.replay.imu.ids.acceleration, scenario->imu.acceleration_id);
  EXPECT_TRUE(s.body_from_lidar.isApprox(scenario->lidar.body_from_lidar, 1e-8));
  EXPECT_TRUE(s.body_from_radar.isApprox(scenario->radar.config.radar_in_body, 1e-8));
}

class BadSetup : public ::testing::Test {
 protected:
  // The simulator's file with one line replaced.
  std::string with(const std::string& from, const std::string& to) {
    std::string text = sim::test::slurp(run_.file("lrodomd.yaml"));
    const auto at = text.find(from);
    if (at == std::string::npos)
      ADD_FAILURE() << "no '" << from << "' in lrodomd.yaml";
    else
      text.replace(at, from.size(), to);
    const std::string path = run_.file("bad.yaml");
    std::ofstream(path) << text;
    return path;
  }
  std::string error_of(const std::string& path) {
    try {
      load_sensor_setup(path);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "accepted";
  }
  std::unique_ptr<sim::Scenario> scenario_ = sim::test::make_check_scenario(4);
  RunDir run_{*scenario_};
};

TEST_F(BadSetup, NamesTheKeyAndWhatIsWrong) {
  EXPECT_NE(error_of(with("model: vlp16", "model: vlp17")).find("sensors.lidar.model: 'vlp17'"),
            std::string::npos);
  EXPECT_NE(error_of(with("base_id: 0x400", "base_id: 0x900")).find("sensors.radar.base_id"),
            std::string::npos);
  EXPECT_NE(error_of(with("data_port:", "data_prot:")).find("sensors.lidar.data_prot: unknown"),
            std::string::npos);
  EXPECT_NE(error_of(with("translation: [0.900000", "translation: [zero"))
                .find("sensors.radar.extrinsic.translation[0]"),
            std::string::npos);
  EXPECT_NE(error_of(run_.file("missing.yaml")).find("missing.yaml"), std::string::npos);
}

}  // namespace
}  // namespace lrodom::bench
