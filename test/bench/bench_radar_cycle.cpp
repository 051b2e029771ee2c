// smartmicro target-list decoding on one core: the pure frame decoders alone, and whole cycles
// through the assembler as the CAN driver thread runs them. The radar sends up to about 18
// cycles per second; core_ppm_at_18Hz is the share of one core that costs at 100 targets, in
// parts per million.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <ctime>
#include <vector>

#include "drivers/smartmicro/radar_cycle_assembler.hpp"
#include "drivers/smartmicro/target_point.hpp"
#include "test/drivers/smartmicro/target_list_encoder.hpp"

namespace {

namespace sm = lrodom::drivers::smartmicro;
namespace enc = lrodom::test::smartmicro;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

constexpr std::uint32_t kBase = 0x400;
constexpr std::size_t kTargets = 100;

// Targets spread over the field of view, so no two frames are alike.
std::vector<enc::Target> spread_targets() {
  std::vector<enc::Target> targets(kTargets);
  for (std::size_t i = 0; i < kTargets; ++i) {
    const double k = static_cast<double>(i);
    targets[i] = {.range_m = 2.0 + 1.7 * k,
                  .azimuth_deg = -60.0 + 1.2 * k,
                  .elevation_deg = -10.0 + 0.2 * k,
                  .radial_speed_mps = -20.0 + 0.4 * k,
                  .rcs_dbsm = -10.0 + 0.3 * k,
                  .power_db = 40.0 + 0.5 * k,
                  .noise_db = 20.0};
  }
  return targets;
}

// Part A and B of 100 targets decoded into points: items are frames.
void BM_DecodeTargetFrames(benchmark::State& state) {
  std::vector<enc::Payload> frames;
  for (const enc::Target& t : spread_targets()) {
    frames.push_back(enc::target_part_a(t));
    frames.push_back(enc::target_part_b(t));
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < frames.size(); i += 2) {
      const sm::TargetPartA a = sm::decode_target_part_a(frames[i], sm::TargetLayout::kV5);
      const sm::TargetPartB b = sm::decode_target_part_b(frames[i + 1]);
      lrodom::core::RadarPoint p = sm::to_radar_point(a, b, false);
      benchmark::DoNotOptimize(p);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frames.size()));
}
BENCHMARK(BM_DecodeTargetFrames)->Repetitions(5)->DisplayAggregatesOnly(true);

// One whole cycle per iteration: 3 header frames and 200 target frames through add_frame.
void BM_AssembleCycle100Targets(benchmark::State& state) {
  const std::vector<lrodom::drivers::can::CanFrame> frames = enc::cycle_frames(
      kBase, enc::CycleInfo{}, spread_targets(), 1'700'000'000LL * 1'000'000'000LL);
  sm::RadarCycleAssembler assembler(sm::RadarCycleConfig{});
  const double cpu_start = thread_cpu_s();
  for (auto _ : state) {
    for (const auto& f : frames) benchmark::DoNotOptimize(assembler.add_frame(f));
    benchmark::DoNotOptimize(assembler.completed().points[kTargets - 1]);
  }
  const double cpu_per_cycle =
      (thread_cpu_s() - cpu_start) / static_cast<double>(state.iterations());
  if (assembler.stats().cycles_complete != static_cast<std::uint64_t>(state.iterations())) {
    state.SkipWithError("a cycle did not complete");
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(frames.size()));
  // CPU time per cycle times 18 cycles per second, in parts per million of one core. (An inverted
  // rate counter would do the division but is printed as seconds.)
  state.counters["core_ppm_at_18Hz"] = cpu_per_cycle * 18.0 * 1e6;
}
BENCHMARK(BM_AssembleCycle100Targets)->Repetitions(5)->DisplayAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
