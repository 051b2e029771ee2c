// lrodomd's runtime, in process, on a simulated run: the threaded replay (driver threads, rings,
// the core thread, the publisher thread) gives the same TUM bytes as the single-threaded replay
// of lrodom-bench, run after run and with rings so small that every thread keeps waiting for
// another, and with the radar and the IMU on buses of their own; the core thread allocates
// nothing per scan after warm-up. Its own binary: it
// replaces the global operator new to count allocations per thread.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include <unistd.h>

#include "daemon/config/config_error.hpp"
#include "daemon/config/lrodomd_config.hpp"
#include "daemon/runtime/runtime.hpp"
#include "test/support/counting_operator_new.hpp"
#include "test/support/loopback_dds.hpp"
#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/bench/lio_bench.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::daemon {
namespace {

// lrodomd publishes on DDS: loopback only, this process's own Discovery Tag, from the start.
[[maybe_unused]] const std::string& kDdsTag = lrodom::test::use_loopback_dds();

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// 20 s of `carpark`: standing, then driving off past the pedestrians.
const sim::test::RunDir& run() {
  static const auto scenario = sim::load_scenario("carpark", {.seed = 5, .duration_s = 20.0});
  static const sim::test::RunDir dir(*scenario);
  return dir;
}

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "lrodom-" + name + "-" + std::to_string(::getpid()) + ".tum";
}

RuntimeSummary replay(const LrodomdConfig& config, const std::string& tum,
                      const std::string& can_log = run().file("can.log")) {
  RuntimeHooks hooks;
  hooks.core_allocation_counter = &lrodom::test::thread_allocations;
  Runtime runtime(config, {ReplayInputs{run().file("lidar.pcap"), can_log, 0.0}, ""}, tum, hooks);
  EXPECT_TRUE(runtime.start().empty());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (!runtime.replay_done() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(runtime.replay_done());
  runtime.shutdown();
  return runtime.summary();
}

std::string bench_tum() {
  const std::string path = temp_path("bench");
  bench::LioCaptureOptions options;
  options.config = run().file("lrodomd.yaml");
  options.pcap = run().file("lidar.pcap");
  options.candump = run().file("can.log");
  options.tum_out = path;
  bench::run_lio_on_captures(options, nullptr);
  std::string text = read_file(path);
  std::remove(path.c_str());
  return text;
}

TEST(RuntimeReplay, GivesTheBenchsBytesEveryTimeWithoutAllocatingInTheCore) {
  const LrodomdConfig config = load_config(run().file("lrodomd.yaml"));
  const std::string truth = bench_tum();
  ASSERT_GT(std::count(truth.begin(), truth.end(), '\n'), 150);
  for (int i = 0; i < 2; ++i) {
    const std::string path = temp_path("runtime");
    const RuntimeSummary s = replay(config, path);
    EXPECT_EQ(read_file(path), truth) << "run " << i;
    std::remove(path.c_str());
    EXPECT_EQ(s.publisher.poses_written,
              static_cast<std::uint64_t>(std::count(truth.begin(), truth.end(), '\n')));
    EXPECT_GT(s.core.scans, 150u);
    EXPECT_EQ(s.core.allocations_after_warmup, 0u);
    EXPECT_EQ(s.core.poses_dropped, 0u);
    EXPECT_EQ(s.core.merger.out_of_order, 0u);
    EXPECT_EQ(s.lidar.scans_late, 0u);
    EXPECT_EQ(s.lidar.assembler.scans_dropped, 0u);
    EXPECT_EQ(s.can.radar_scans_late + s.can.imu_samples_late, 0u);
    EXPECT_EQ(s.can.radar_scans_dropped + s.can.imu_samples_dropped, 0u);
    EXPECT_TRUE(s.lidar.finished && s.can.finished && s.core.finished);
  }
}

// The smallest rings the configuration allows (driver_settings.hpp): every producer keeps
// waiting for the core, and the core for the producers.
TEST(RuntimeReplay, TheSmallestRingsChangeNothing) {
  LrodomdConfig config = load_config(run().file("lrodomd.yaml"));
  config.runtime.lidar_ring = 1;
  config.runtime.radar_ring = 4;  // 20 Hz over 120 ms: 2.4, and one more
  config.runtime.imu_ring = 32;   // 200 Hz over 120 ms: 24, and one more, to a power of two
  config.runtime.pose_ring = 1;
  const std::string path = temp_path("tiny");
  replay(config, path);
  EXPECT_EQ(read_file(path), bench_tum());
  std::remove(path.c_str());
}

// The run's log as two buses would have recorded it: the IMU's frames (ids below the radar's)
// on can1, the radar's on can0, the same times and order.
std::string split_can_log(std::uint32_t radar_base_id) {
  const std::string path =
      ::testing::TempDir() + "lrodom-two-buses-" + std::to_string(::getpid()) + ".log";
  std::ifstream in(run().file("can.log"));
  std::ofstream out(path);
  std::string line;
  while (std::getline(in, line)) {
    // "(1780300800.003984) can0 005#15F7C000"
    const std::size_t name = line.find(" can0 ");
    const std::size_t hash = line.find('#');
    if (name != std::string::npos && hash != std::string::npos &&
        std::stoul(line.substr(name + 6, hash - name - 6), nullptr, 16) < radar_base_id) {
      line.replace(name, 6, " can1 ");
    }
    out << line << '\n';
  }
  return path;
}

TEST(RuntimeReplay, RadarAndImuOnTwoBusesGiveTheSameBytes) {
  LrodomdConfig config = load_config(run().file("lrodomd.yaml"));
  ASSERT_EQ(config.sensors.radar.interface, "can0");
  const drivers::xsens::MtiCanIds& ids = config.sensors.imu.ids;
  for (const std::uint32_t id : {ids.error, ids.sample_time, ids.group_counter, ids.status_word,
                                 ids.quaternion, ids.rate_of_turn, ids.acceleration}) {
    ASSERT_LT(id, config.sensors.radar.base_id);  // what split_can_log relies on
  }
  config.sensors.can.push_back({"can1", 1'000'000});
  config.sensors.imu.interface = "can1";
  const std::string log = split_can_log(config.sensors.radar.base_id);
  const std::string path = temp_path("two-buses");
  const RuntimeSummary s = replay(config, path, log);
  EXPECT_EQ(read_file(path), bench_tum());
  std::remove(path.c_str());
  std::remove(log.c_str());
  ASSERT_EQ(s.can.bus_count, 2u);
  EXPECT_EQ(s.can_interfaces, (std::vector<std::string>{"can0", "can1"}));
  EXPECT_GT(s.can.buses[0].dispatch.radar_frames, 0u);
  EXPECT_EQ(s.can.buses[0].dispatch.imu_frames, 0u);
  EXPECT_EQ(s.can.buses[0].dispatch.unclaimed_frames, 0u);
  EXPECT_GT(s.can.buses[1].dispatch.imu_frames, 0u);
  EXPECT_EQ(s.can.buses[1].dispatch.radar_frames, 0u);
  EXPECT_EQ(s.can.buses[1].dispatch.unclaimed_frames, 0u);
  EXPECT_EQ(s.can.frames_unknown_bus, 0u);
}

TEST(RuntimeReplay, RingsTooSmallForTheLookAheadAreAConfigurationError) {
  LrodomdConfig config = load_config(run().file("lrodomd.yaml"));
  config.runtime.imu_ring = 16;
  try {
    const ReplayInputs replay{run().file("lidar.pcap"), run().file("can.log"), 0.0};
    Runtime runtime(config, {replay, ""}, "");
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "runtime.rings.imu_samples: 16 is not allowed (at least 25: the IMU's rate over "
              "twice the CAN look-ahead of 60 ms)");
  }
}

}  // namespace
}  // namespace lrodom::daemon
