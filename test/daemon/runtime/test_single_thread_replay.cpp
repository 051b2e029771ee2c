// The single-threaded replay (the daemon's drivers, stepped) against the simulator's own counts
// of what it wrote: every IMU sample and radar cycle of the log handed on, every whole scan of
// the pcap, all in the input merger's order (time, then IMU, radar, LiDAR), with the LiDAR
// present and with it silent.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <tuple>
#include <utility>
#include <vector>

#include "daemon/config/lrodomd_config.hpp"
#include "daemon/runtime/single_thread_replay.hpp"
#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::daemon {
namespace {

using core::InputStream;
using Handed = std::pair<core::TimeNs, InputStream>;

struct Replayed {
  std::vector<Handed> order;
  std::size_t imu = 0, radar = 0, whole_scans = 0, partial_scans = 0;
};

Replayed replay_all(const sim::test::RunDir& run) {
  SingleThreadReplay replay(run.file("lidar.pcap"), run.file("can.log"),
                            driver_settings_of(load_config(run.file("lrodomd.yaml")).sensors));
  Replayed r;
  replay.on_imu([&](const core::ImuSample& i) {
    r.order.emplace_back(i.time_ns, InputStream::kImu);
    ++r.imu;
  });
  replay.on_radar([&](const core::RadarScan& c) {
    r.order.emplace_back(c.time_ns, InputStream::kRadar);
    ++r.radar;
  });
  while (const core::LidarScan* scan = replay.next()) {
    r.order.emplace_back(scan->end_ns, InputStream::kLidar);
    ++(scan->partial ? r.partial_scans : r.whole_scans);
  }
  for (const InputStream stream : {InputStream::kImu, InputStream::kRadar, InputStream::kLidar}) {
    EXPECT_EQ(replay.late(stream), 0u);
  }
  // Stepped in this thread, the drivers never find a ring full (single_thread_replay.cpp).
  EXPECT_EQ(replay.lidar_stats().assembler.scans_dropped, 0u);
  EXPECT_EQ(replay.can_stats().radar_scans_dropped, 0u);
  EXPECT_EQ(replay.can_stats().imu_samples_dropped, 0u);
  EXPECT_TRUE(replay.lidar_stats().finished && replay.can_stats().finished);
  return r;
}

// By time (a radar cycle placed the default radar lead after its measurement), then
// IMU < radar < LiDAR: so every scan comes after the IMU samples up to its end and before the
// one past it.
void expect_merger_order(const std::vector<Handed>& order) {
  constexpr core::TimeNs kLead = 30'000'000;  // sensors.radar.scan_lead_ms's default
  std::vector<Handed> placed = order;
  for (Handed& h : placed) h.first += h.second == InputStream::kRadar ? kLead : 0;
  EXPECT_TRUE(std::is_sorted(placed.begin(), placed.end()));
}

TEST(SingleThreadReplay, HandsOnEverythingTheSimulatorWroteInTimeOrder) {
  const auto s = sim::load_scenario("carpark", {.seed = 3, .duration_s = 8.0});
  const sim::test::RunDir run(*s);
  const Replayed r = replay_all(run);
  EXPECT_EQ(r.imu, run.summary().can.imu_samples);
  EXPECT_EQ(r.radar, run.summary().can.radar_cycles);
  // The simulator counts the revolutions it swept; the first and the last are cut by the run's
  // ends, so the replay sees them partial.
  EXPECT_GE(r.whole_scans + r.partial_scans, run.summary().lidar.scans - 1);
  EXPECT_LE(r.whole_scans + r.partial_scans, run.summary().lidar.scans + 1);
  EXPECT_LE(r.partial_scans, 2u);
  expect_merger_order(r.order);
}

TEST(SingleThreadReplay, ASilentLidarHoldsNothingBack) {
  auto s = sim::load_scenario("carpark", {.seed = 3, .duration_s = 8.0});
  s->lidar.deleted.push_back(
      {s->start_ns + 2 * core::kNsPerSec, s->start_ns + 6 * core::kNsPerSec});
  const sim::test::RunDir run(*s);
  const Replayed r = replay_all(run);
  EXPECT_EQ(r.imu, run.summary().can.imu_samples);
  EXPECT_EQ(r.radar, run.summary().can.radar_cycles);
  expect_merger_order(r.order);
  // Inside the gap the IMU and the radar still come, in time: 4 s at 200 Hz.
  std::size_t imu_in_gap = 0;
  for (const auto& [t, stream] : r.order) {
    imu_in_gap += stream == InputStream::kImu &&
                  t > s->start_ns + 2 * core::kNsPerSec + 100'000'000 &&
                  t < s->start_ns + 6 * core::kNsPerSec - 100'000'000;
  }
  EXPECT_NEAR(static_cast<double>(imu_in_gap), 3.8 * 200, 4);
}

}  // namespace
}  // namespace lrodom::daemon
