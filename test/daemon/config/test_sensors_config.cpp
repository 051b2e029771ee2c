// lrodomd.yaml's sensors: section: the values a simulated run's file gives (hand-computed from
// its text), the defaults, and an error naming the key path, the value and what is allowed for
// each kind of mistake.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test/daemon/config/config_text.hpp"
#include "test/support/has_text.hpp"

namespace lrodom::daemon {
namespace {

using test::error_of;
using test::kSimulatorSensors;
using test::with;

using lrodom::test::has;

TEST(SensorsConfig, ReadsTheSimulatorsFile) {
  const SensorsConfig s = parse_config(kSimulatorSensors, "run.yaml").sensors;
  EXPECT_EQ(s.lidar.model, core::LidarModel::kVlp16);
  EXPECT_EQ(s.lidar.return_mode, core::ReturnMode::kStrongest);
  EXPECT_EQ(s.lidar.source_address, (192u << 24) | (168u << 16) | (1u << 8) | 201u);
  EXPECT_EQ(s.lidar.data_port, 2368);
  EXPECT_EQ(s.lidar.position_port, 8308);
  EXPECT_EQ(s.lidar.rpm, 600.0);
  EXPECT_TRUE(s.lidar.body_from_lidar.translation().isApprox(Eigen::Vector3d(0.1, 0.0, 0.3)));
  ASSERT_EQ(s.can.size(), 1u);
  EXPECT_EQ(s.can[0].interface, "can0");
  EXPECT_EQ(s.can[0].bit_rate, 1'000'000u);
  EXPECT_EQ(s.radar.interface, "can0");
  EXPECT_EQ(s.radar.base_id, 0x400u);
  EXPECT_EQ(s.radar.cycle_rate_hz, 20.0);
  EXPECT_EQ(s.radar.latency_ns, 5'100'000);
  EXPECT_EQ(s.radar.scan_lead_ns, 30'000'000);  // absent: the default
  // (cos 7.5 deg, 0, sin 7.5 deg, 0): pitched 15 deg about y, so its x axis points down-forward.
  const double pitch = 15.0 * std::numbers::pi / 180.0;
  EXPECT_TRUE((s.radar.body_from_radar.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d(std::cos(pitch), 0.0, -std::sin(pitch)), 1e-8));
  EXPECT_EQ(s.imu.rate_hz, 200.0);
  EXPECT_TRUE(s.imu.sends_sample_time);
  EXPECT_EQ(s.imu.ids.sample_time, 0x005u);
  EXPECT_EQ(s.imu.ids.acceleration, 0x034u);
  EXPECT_EQ(s.imu.ids.error, 0x001u);  // absent: the MTi's default
  EXPECT_EQ(s.imu.latency_ns, 2'000'000);
}

TEST(SensorsConfig, WithoutACanListTheSensorsBusesAreTheList) {
  std::string text = with(kSimulatorSensors, "  can:\n    - interface: can0\n      bit_rate: 1000000\n", "");
  text = with(text, "    interface: can0\n    rate_hz", "    interface: can1\n    rate_hz");
  const SensorsConfig s = parse_config(text, "run.yaml").sensors;
  ASSERT_EQ(s.can.size(), 2u);
  EXPECT_EQ(s.can[0].interface, "can0");
  EXPECT_EQ(s.can[1].interface, "can1");
  EXPECT_EQ(s.bus_of("can1"), 1u);
  EXPECT_EQ(s.bus_of("can7"), 2u);
}

TEST(SensorsConfig, AcceptsEveryReturnModeAndModel) {
  const SensorsConfig s = parse_config(
      with(with(kSimulatorSensors, "return_mode: strongest", "return_mode: dual"), "model: vlp16",
           "model: vlp32c"),
      "run.yaml").sensors;
  EXPECT_EQ(s.lidar.return_mode, core::ReturnMode::kDual);
  EXPECT_EQ(s.lidar.model, core::LidarModel::kVlp32c);
}

TEST(SensorsConfig, ErrorsNameTheKeyTheValueAndWhatIsAllowed) {
  const std::string& t = kSimulatorSensors;
  EXPECT_PRED2(has, error_of(with(t, "data_port: 2368", "data_port: 0")),
               "test.yaml: sensors.lidar.data_port: 0 is not allowed (an integer 1..65535");
  EXPECT_PRED2(has, error_of(with(t, "data_port: 2368", "data_port: 70000")),
               "sensors.lidar.data_port: 70000 is not allowed");
  EXPECT_PRED2(has, error_of(with(t, "position_port: 8308", "position_port: 2368")),
               "sensors.lidar.position_port: 2368 is not allowed (a port other than data_port)");
  EXPECT_PRED2(has, error_of(with(t, "model: vlp16", "model: vlp17")),
               "sensors.lidar.model: vlp17 is not allowed (vlp16, puck_hires, hdl32e, vlp32c)");
  EXPECT_PRED2(has, error_of(with(t, "return_mode: strongest", "return_mode: first")),
               "sensors.lidar.return_mode: first is not allowed (strongest, last, dual)");
  EXPECT_PRED2(has, error_of(with(t, "192.168.1.201", "192.168.1.301")),
               "sensors.lidar.source_address: 192.168.1.301 is not allowed (an IPv4 address");
  EXPECT_PRED2(has, error_of(with(t, "rpm: 600.0", "rpm: 2400")),
               "sensors.lidar.rpm: 2400 is not allowed (300..1200 rpm)");
  EXPECT_PRED2(has, error_of(with(t, "data_port:", "data_prot:")),
               "sensors.lidar.data_prot: unknown key");
  EXPECT_PRED2(has, error_of(with(t, "translation: [0.900000", "translation: [zero")),
               "sensors.radar.extrinsic.translation: [zero, 0.000000, 0.100000] is not a "
               "translation (3 numbers");
  EXPECT_PRED2(has, error_of(with(t, "[0.991444861, 0.000000000, 0.130526192",
                                  "[0.5, 0.000000000, 0.130526192")),
               "sensors.radar.extrinsic.rotation_wxyz: has norm 0.51");
  EXPECT_PRED2(has,
               error_of(with(t, "    extrinsic:\n      translation: [0.100000, 0.000000, 0.300000]\n"
                                "      rotation_wxyz: [1.000000000, 0.000000000, 0.000000000, "
                                "0.000000000]\n  can:",
                             "  can:")),
               "sensors.lidar.extrinsic: is missing (required)");
  EXPECT_PRED2(has, error_of(with(t, "base_id: 0x400", "base_id: 0x790")),
               "sensors.radar.base_id: 0x790 is not allowed (an integer 0..1919");
  EXPECT_PRED2(has, error_of(with(t, "type: smartmicro", "type: continental")),
               "sensors.radar.type: continental is not allowed (smartmicro)");
  EXPECT_PRED2(has, error_of(with(t, "interface: can0\n    layout", "interface: can1\n    layout")),
               "sensors.radar.interface: can1 is not allowed (one of the buses listed under can)");
  EXPECT_PRED2(has, error_of(with(t, "- interface: can0", "- interface: can0/x")),
               "sensors.can[0].interface: 'can0/x' is not allowed (a network interface name");
  EXPECT_PRED2(has, error_of(with(t, "bit_rate: 1000000", "bit_rate: 2000000")),
               "sensors.can[0].bit_rate: 2000000 is not allowed");
  EXPECT_PRED2(has,
               error_of(with(t, "      bit_rate: 1000000\n",
                             "      bit_rate: 1000000\n    - interface: can0\n")),
               "sensors.can[1].interface: can0 is not allowed (listed twice)");
  EXPECT_PRED2(has, error_of(with(t, "sends_sample_time: true", "sends_sample_time: yes please")),
               "sensors.imu.sends_sample_time: yes please is not allowed (true or false)");
  EXPECT_PRED2(has, error_of(with(t, "quaternion: 0x021", "quaternion: 0x821")),
               "sensors.imu.ids.quaternion: 0x821 is not allowed");
  EXPECT_PRED2(has,
               error_of(with(t, "      translation: [0.000000, 0.000000, 0.000000]",
                             "      translation: [0.050000, 0.000000, 0.000000]")),
               "sensors.imu.extrinsic: is not allowed (the identity only");
  EXPECT_PRED2(has, error_of(with(t, "latency_ms: 5.100", "latency_ms: -1")),
               "sensors.radar.latency_ms: -1 is not allowed (0..1000 ms)");
  const std::string lead = "latency_ms: 5.100\n    scan_lead_ms: ";
  EXPECT_EQ(parse_config(with(t, "latency_ms: 5.100", lead + "12.5"), "t.yaml")
                .sensors.radar.scan_lead_ns,
            12'500'000);
  EXPECT_PRED2(has, error_of(with(t, "latency_ms: 5.100", lead + "-3")),
               "sensors.radar.scan_lead_ms: -3 is not allowed (0..1000 ms)");
  // At or past the radar's age limit (odometry.max_radar_age_s, 150 ms) no scan has a cycle.
  EXPECT_PRED2(has, error_of(with(t, "latency_ms: 5.100", lead + "150")),
               "sensors.radar.scan_lead_ms: 150 ms is not allowed (below "
               "odometry.max_radar_age_s, 150 ms");
  const std::string older = "odometry:\n  max_radar_age_s: 0.2\n";
  EXPECT_EQ(error_of(with(t, "latency_ms: 5.100", lead + "150") + older), "accepted");
}

TEST(LrodomdConfig, FileLevelErrorsSayWhere) {
  EXPECT_PRED2(has, error_of(""), "test.yaml: the file is empty");
  EXPECT_PRED2(has, error_of("odometry: {}\n"), "test.yaml: sensors: is missing (required)");
  EXPECT_PRED2(has, error_of(kSimulatorSensors + "odometri: {}\n"),
               "test.yaml: odometri: unknown key");
  // A tab where YAML wants spaces, on the file's line 3.
  EXPECT_PRED2(has, error_of("sensors:\n  lidar:\n\tmodel: vlp16\n"), "test.yaml:3:");
  EXPECT_PRED2(has, error_of("- a\n- b\n"), "test.yaml: (top level): [a, b] is not a map");
  try {
    load_config("/nonexistent/lrodomd.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_PRED2(has, e.what(), "/nonexistent/lrodomd.yaml: cannot be read (No such file");
  }
}

}  // namespace
}  // namespace lrodom::daemon
