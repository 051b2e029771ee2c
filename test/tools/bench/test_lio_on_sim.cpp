// The whole odometry pipeline on a simulated minute of the `carpark` scenario, decoded by the
// project's drivers and graded against the simulator's ground truth (APE after SE(3)
// alignment): clean LiDAR, and the LiDAR deleted for 15 s, where the radar-aided filter must
// hold on and LiDAR + IMU alone must not. Its own binary: it replaces the global operator new
// and counts the allocations of every scan after warm-up, over more than 500 scans.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>

#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/bench/lio_bench.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace {
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t al) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t al) { return operator new(size, al); }
// The nothrow forms too (std::stable_sort's buffer uses them), so that every new of this binary
// pairs with the deletes below.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(al);
  return std::aligned_alloc(a, (size + a - 1) / a * a);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t& tag) noexcept {
  return operator new(size, al, tag);
}
// Not inlined, new nor delete: g++ would otherwise see free() meet a new-expression's
// pointer and warn (-Wmismatched-new-delete), although these operators new are malloc.
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t,
                                         const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace lrodom::bench {
namespace {

using sim::test::RunDir;

constexpr double kMinute = 60.0;

std::uint64_t allocations() { return g_allocations.load(std::memory_order_relaxed); }

// `carpark`, its first minute: 5 s standing, then about 54 m along the south lane and round the
// first corner; pedestrians and the car as in the full run.
std::unique_ptr<sim::Scenario> minute_of_carpark(bool delete_lidar) {
  auto s = sim::load_scenario("carpark", {.seed = 7, .duration_s = kMinute});
  if (delete_lidar) {
    // 15 s without the LiDAR, from 30 s: through the corner, where drift shows most.
    s->lidar.deleted.push_back(
        {s->start_ns + 30 * core::kNsPerSec, s->start_ns + 45 * core::kNsPerSec});
  }
  return s;
}

LioFigures run(const sim::Scenario& s, const RunDir& dir, core::OdometryMethod method) {
  core::PipelineConfig config;
  config.method = method;
  return evaluate_lio(s, dir.path(), config, "", allocations);
}

// Each run is simulated on first use, once per process (ctest runs each test in its own).
struct SimulatedMinute {
  std::unique_ptr<sim::Scenario> scenario;
  std::unique_ptr<RunDir> run;
};

const SimulatedMinute& minute(bool delete_lidar) {
  static SimulatedMinute runs[2];
  SimulatedMinute& m = runs[delete_lidar ? 1 : 0];
  if (!m.run) {
    m.scenario = minute_of_carpark(delete_lidar);
    m.run = std::make_unique<RunDir>(*m.scenario);
  }
  return m;
}

TEST(LioOnSim, FusionFollowsTheGroundTruthWithoutAllocating) {
  const SimulatedMinute& clean = minute(false);
  const LioFigures f = run(*clean.scenario, *clean.run, core::OdometryMethod::kFusion);
  EXPECT_GE(f.scans, 590u);
  ASSERT_TRUE(f.eval.has_value());
  EXPECT_GE(f.eval->matched_poses, 580u);
  EXPECT_GT(f.eval->distance_m, 45.0);
  EXPECT_LT(f.eval->ape_translation_m.rmse, 0.3);  // the target for clean LiDAR
  EXPECT_EQ(f.scans_rejected, 0u);
  EXPECT_EQ(f.scans_lidar, f.scans);  // no smoke: the selector keeps the LiDAR
  // Counted over every scan after the first 10: more than 500.
  EXPECT_EQ(f.allocations_per_scan, 0.0);
}

TEST(LioOnSim, LidarAloneFollowsCleanLidarToo) {
  const SimulatedMinute& clean = minute(false);
  const LioFigures f = run(*clean.scenario, *clean.run, core::OdometryMethod::kLidar);
  ASSERT_TRUE(f.eval.has_value());
  EXPECT_LT(f.eval->ape_translation_m.rmse, 0.3);
  EXPECT_EQ(f.allocations_per_scan, 0.0);
}

TEST(LioOnSim, RecordedCapturesRunFromTheirSensorConfiguration) {
  // The same run through the recorded-run entry point: the sensors from the lrodomd.yaml the
  // simulator wrote, the ground truth from its file. The estimate is stamped on the captures'
  // clock, 1.7 ms from the truth's at this walking pace: a few millimetres.
  const RunDir& run = *minute(false).run;
  LioCaptureOptions options;
  options.config = run.file("lrodomd.yaml");
  options.pcap = run.file("lidar.pcap");
  options.candump = run.file("can.log");
  options.groundtruth = run.file("groundtruth.tum");
  const LioFigures f = run_lio_on_captures(options, allocations);
  ASSERT_TRUE(f.eval.has_value());
  EXPECT_GE(f.scans, 590u);
  EXPECT_LT(f.eval->ape_translation_m.rmse, 0.3);
  EXPECT_EQ(f.allocations_per_scan, 0.0);
}

TEST(LioOnSim, RadarCarriesTheFilterThroughALidarGap) {
  const SimulatedMinute& gap = minute(true);
  const LioFigures fusion = run(*gap.scenario, *gap.run, core::OdometryMethod::kFusion);
  const LioFigures lidar = run(*gap.scenario, *gap.run, core::OdometryMethod::kLidar);
  ASSERT_TRUE(fusion.eval.has_value());
  ASSERT_TRUE(lidar.eval.has_value());
  // 150 scans fewer than the clean run.
  EXPECT_LT(fusion.scans, 460u);
  EXPECT_LT(fusion.eval->ape_translation_m.rmse, 1.0);  // the target
  // The IMU alone for 15 s drifts by metres.
  EXPECT_GT(lidar.eval->ape_translation_m.rmse, 3.0 * fusion.eval->ape_translation_m.rmse);
  EXPECT_EQ(fusion.allocations_per_scan, 0.0);
}

}  // namespace
}  // namespace lrodom::bench
