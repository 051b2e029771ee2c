// The replay's sensor setup from what lrodom-sim writes beside its captures (lrodomd.yaml, read
// by the daemon's loader) against the scenario it came from.

#include <gtest/gtest.h>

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
  const SensorSetup s = sensor_setup_of_run(run.path());
  EXPECT_EQ(s.drivers.lidar_data_port, scenario->lidar.data_destination.port);
  EXPECT_EQ(s.drivers.can_interfaces, std::vector<std::string>{scenario->can_interface});
  EXPECT_EQ(s.drivers.radar.base_id, scenario->radar.config.base_id);
  EXPECT_EQ(s.drivers.radar.latency_ns, scenario->radar.config.frame_ready_delay_ns);
  EXPECT_EQ(s.drivers.imu.latency_ns, scenario->imu.frame_ready_delay_ns);
  EXPECT_EQ(s.drivers.imu.ids.acceleration, scenario->imu.acceleration_id);
  EXPECT_EQ(s.drivers.imu.ids.sample_time, scenario->imu.sample_time_id);
  EXPECT_EQ(s.drivers.lidar.model, core::LidarModel::kVlp16);  // the simulator's LiDAR
  EXPECT_EQ(s.drivers.lidar.host_clock.has_value(), !scenario->lidar.gps);
  EXPECT_TRUE(s.body_from_lidar.isApprox(scenario->lidar.body_from_lidar, 1e-8));
  EXPECT_TRUE(s.body_from_radar.isApprox(scenario->radar.config.radar_in_body, 1e-8));
}

}  // namespace
}  // namespace lrodom::bench
