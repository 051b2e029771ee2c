// The files of a run besides the captures: ground truth, configs, and determinism.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <string>

#include "test/tools/sim/runner/check_scenario.hpp"

namespace lrodom::sim {
namespace {

using namespace test;  // NOLINT: this directory's fixture

const char* const kFiles[] = {"lidar.pcap",
                              "can.log",
                              "groundtruth.tum",
                              "labels/lidar_scans.csv",
                              "labels/radar_cycles.csv",
                              "labels/radar_targets.csv",
                              "labels/objects.csv",
                              "lrodomd.yaml",
                              "scenario.yaml"};

TEST(RunOutputs, SameSeedGivesByteIdenticalFilesAndAnotherSeedDoesNot) {
  const auto a = make_check_scenario(5);
  const auto b = make_check_scenario(5);
  const auto c = make_check_scenario(6);
  const RunDir ra(*a), rb(*b), rc(*c);
  for (const char* f : kFiles) {
    const std::string bytes = slurp(ra.file(f));
    EXPECT_FALSE(bytes.empty()) << f;
    EXPECT_EQ(bytes, slurp(rb.file(f))) << f;
  }
  // The capture's jitter, the smoke and the radar's draws all follow the seed.
  EXPECT_NE(slurp(ra.file("lidar.pcap")), slurp(rc.file("lidar.pcap")));
  EXPECT_NE(slurp(ra.file("can.log")), slurp(rc.file("can.log")));
}

TEST(RunOutputs, GroundTruthIsTheTrajectoryAt200Hz) {
  const auto s = make_check_scenario(1);
  const RunDir run(*s);
  std::ifstream in(run.file("groundtruth.tum"));
  std::string line;
  std::size_t poses = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string t;
    double x, y, z, qx, qy, qz, qw;
    ASSERT_TRUE(fields >> t >> x >> y >> z >> qx >> qy >> qz >> qw) << line;
    // The time is printed to the nanosecond: seconds, a dot, 9 digits.
    const core::TimeNs expected_t = kStart + static_cast<core::TimeNs>(poses) * 5'000'000;
    const std::size_t dot = t.find('.');
    ASSERT_EQ(t.size() - dot, 10u) << t;
    EXPECT_EQ(std::stoll(t.substr(0, dot)) * core::kNsPerSec + std::stoll(t.substr(dot + 1)),
              expected_t);
    const BodyState b = s->trajectory.state(expected_t);
    // Positions to the micrometre, the quaternion to 1e-9, as printed; the sign of a
    // quaternion is free, so compare up to it.
    EXPECT_NEAR(x, b.position.x(), 1e-6);
    EXPECT_NEAR(y, b.position.y(), 1e-6);
    EXPECT_NEAR(z, b.position.z(), 1e-6);
    const Eigen::Quaterniond q(qw, qx, qy, qz);
    EXPECT_NEAR(std::abs(q.dot(b.orientation)), 1.0, 1e-8);
    ++poses;
  }
  EXPECT_EQ(poses, 601u);  // 0 .. 3 s inclusive
}

TEST(RunOutputs, SensorConfigMatchesTheScenario) {
  const auto s = make_check_scenario(1);
  const RunDir run(*s);
  const YAML::Node root = YAML::LoadFile(run.file("lrodomd.yaml"));
  const YAML::Node sensors = root["sensors"];
  EXPECT_EQ(sensors["lidar"]["model"].as<std::string>(), "vlp16");
  EXPECT_EQ(sensors["lidar"]["data_port"].as<int>(), 2368);
  EXPECT_DOUBLE_EQ(sensors["lidar"]["extrinsic"]["translation"][2].as<double>(), 1.8);
  EXPECT_EQ(sensors["radar"]["base_id"].as<int>(), 0x400);
  EXPECT_EQ(sensors["radar"]["interface"].as<std::string>(), "can0");
  EXPECT_DOUBLE_EQ(sensors["radar"]["extrinsic"]["translation"][0].as<double>(), 0.9);
  // Pitched by -2 deg about y: w = cos(1 deg), y = -sin(1 deg).
  EXPECT_NEAR(sensors["radar"]["extrinsic"]["rotation_wxyz"][0].as<double>(), std::cos(kDegToRad),
              1e-9);
  EXPECT_NEAR(sensors["radar"]["extrinsic"]["rotation_wxyz"][2].as<double>(), -std::sin(kDegToRad),
              1e-9);
  EXPECT_EQ(sensors["imu"]["ids"]["acceleration"].as<int>(), 0x034);
  EXPECT_DOUBLE_EQ(sensors["imu"]["rate_hz"].as<double>(), 200.0);
  EXPECT_EQ(slurp(run.file("scenario.yaml")), s->resolved_yaml);
}

TEST(RunOutputs, AnUnwritableDirectoryIsAnErrorNamingIt) {
  const auto s = make_check_scenario(1);
  try {
    run_scenario(*s, "/proc/lrodom-sim-cannot-be-here");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/proc/lrodom-sim-cannot-be-here"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lrodom::sim
