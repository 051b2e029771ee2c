// The sensors section as the drivers take it: the simulator's file mapped field by field (the
// values written in it), and a configuration the CAN path cannot read refused at start-up.

#include "daemon/config/driver_settings.hpp"

#include <gtest/gtest.h>

#include "test/daemon/config/config_text.hpp"

namespace lrodom::daemon {
namespace {

TEST(DriverSettings, TheSimulatorsSensorsAsTheDriversTakeThem) {
  const DriverSettings d =
      driver_settings_of(parse_config(test::kSimulatorSensors, "test.yaml").sensors);
  EXPECT_EQ(d.lidar.model, core::LidarModel::kVlp16);
  EXPECT_EQ(d.lidar.cut_azimuth_deg, 0.0);
  EXPECT_EQ(d.lidar_data_port, 2368);
  EXPECT_EQ(d.lidar_position_port, 8308);
  EXPECT_EQ(d.can_interface, "can0");
  EXPECT_EQ(d.radar.base_id, 0x400u);
  EXPECT_EQ(d.radar.latency_ns, 5'100'000);
  EXPECT_EQ(d.imu.latency_ns, 2'000'000);
  EXPECT_EQ(d.imu.ids.rate_of_turn, 0x032u);
  EXPECT_TRUE(d.imu.sensor_sends_sample_time);
  EXPECT_EQ(d.scan_wait_ns, 10'000'000);  // two periods at 200 Hz
}

TEST(DriverSettings, TheRadarAndTheImuMustShareOneBus) {
  SensorsConfig sensors;
  sensors.can = {{"can0", 1'000'000}, {"can1", 500'000}};
  sensors.radar.interface = "can0";
  sensors.imu.interface = "can1";
  try {
    driver_settings_of(sensors);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sensors.imu.interface: can1 is not allowed"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lrodom::daemon
