// The sensors section as the drivers take it: the simulator's file mapped field by field (the
// values written in it), and the CAN buses as the dispatchers and a candump log take them.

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
  EXPECT_EQ(d.can_interfaces, std::vector<std::string>{"can0"});
  EXPECT_EQ(d.radar_bus, 0);
  EXPECT_EQ(d.imu_bus, 0);
  EXPECT_EQ(d.radar.base_id, 0x400u);
  EXPECT_EQ(d.radar.latency_ns, 5'100'000);
  EXPECT_EQ(d.imu.latency_ns, 2'000'000);
  EXPECT_EQ(d.imu.ids.rate_of_turn, 0x032u);
  EXPECT_TRUE(d.imu.sensor_sends_sample_time);
  EXPECT_EQ(d.radar_lead_ns, 30'000'000);  // sensors.radar.scan_lead_ms's default
}

TEST(DriverSettings, OneBusCarriesBothDecoders) {
  const DriverSettings d =
      driver_settings_of(parse_config(test::kSimulatorSensors, "test.yaml").sensors);
  const std::vector<drivers::io::CanBusConfig> buses = can_bus_configs(d);
  ASSERT_EQ(buses.size(), 1u);
  EXPECT_EQ(buses[0].bus, 0);
  ASSERT_TRUE(buses[0].radar.has_value());
  EXPECT_EQ(buses[0].radar->base_id, 0x400u);
  ASSERT_TRUE(buses[0].imu.has_value());
  const std::vector<drivers::capture::CandumpBus> log = candump_buses(d);
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0].interface, "can0");
}

TEST(DriverSettings, RadarAndImuOnTheirOwnBuses) {
  SensorsConfig sensors;
  sensors.can = {{"can0", 1'000'000}, {"can1", 500'000}};
  sensors.radar.interface = "can1";
  sensors.imu.interface = "can0";
  const DriverSettings d = driver_settings_of(sensors);
  // The radar's bus first, then the IMU's.
  EXPECT_EQ(d.can_interfaces, (std::vector<std::string>{"can1", "can0"}));
  EXPECT_EQ(d.radar_bus, 0);
  EXPECT_EQ(d.imu_bus, 1);
  const std::vector<drivers::io::CanBusConfig> buses = can_bus_configs(d);
  ASSERT_EQ(buses.size(), 2u);
  EXPECT_EQ(buses[0].bus, 0);
  EXPECT_TRUE(buses[0].radar.has_value());
  EXPECT_FALSE(buses[0].imu.has_value());
  EXPECT_EQ(buses[1].bus, 1);
  EXPECT_FALSE(buses[1].radar.has_value());
  EXPECT_TRUE(buses[1].imu.has_value());
  const std::vector<drivers::capture::CandumpBus> log = candump_buses(d);
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0].interface, "can1");
  EXPECT_EQ(log[0].bus, 0);
  EXPECT_EQ(log[1].interface, "can0");
  EXPECT_EQ(log[1].bus, 1);
}

}  // namespace
}  // namespace lrodom::daemon
