// Time per select() on a VLP-16-sized scan (about 29,000 points) with 128 radar targets (30 %
// moving) and the 9 earlier cycles of the default 0.5 s memory, in both modes and with both
// match rules, on a clear scan and on one with smoke ahead right; and the radar ego-velocity
// estimate followed by select(), the whole per-scan radar/fusion cost.
// Issue 5's target: median <= 2 ms per scan on one core.

#include <benchmark/benchmark.h>

#include <array>

#include "core/fusion/body_motion.hpp"
#include "core/fusion/input_selector.hpp"
#include "core/radar/ego_velocity.hpp"
#include "test/core/fusion/synthetic_scene.hpp"

namespace {

namespace core = lrodom::core;
namespace t = lrodom::test;

struct Inputs {
  core::LidarScan scan{30000};
  core::RadarScan radar;
  core::RadarSplit split;
  core::EgoVelocity ego;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  // The same targets 50 ms, 100 ms, ... earlier: every moving target is confirmed.
  std::array<core::RadarScan, 9> earlier_scans;
  std::array<core::EarlierRadarCycle, 9> earlier;

  explicit Inputs(bool smoke) {
    const t::Scene scene;
    core::LidarScan full(30000);
    t::vlp16_scan(scene, 1813, full);
    for (const auto& p : full.points()) {
      const bool hidden = smoke && t::hidden_by_smoke(p);
      if (!hidden) scan.grow(1)[0] = p;
    }
    scan.start_ns = full.start_ns;
    scan.end_ns = full.end_ns;
    t::radar_targets(scene, 128, 3, radar, split, ego);
    motion =
        core::body_motion_between({}, radar.time_ns, scan.end_ns, Eigen::Vector3d{8.0, 0.0, 0.0});
    for (std::size_t i = 0; i < earlier.size(); ++i) {
      earlier_scans[i] = radar;
      earlier_scans[i].time_ns = radar.time_ns - 50'000'000 * static_cast<core::TimeNs>(i + 1);
      earlier[i] = {&earlier_scans[i], &ego, &split, motion};
    }
  }
};

void report(benchmark::State& state, const core::FusionInput& out, std::size_t scan_size) {
  state.counters["lidar_in"] = static_cast<double>(scan_size);
  state.counters["points_out"] = static_cast<double>(out.size());
  state.counters["removed"] = static_cast<double>(out.stats.points_removed);
  state.counters["moving_used"] = static_cast<double>(out.stats.dynamic_targets_used);
  state.counters["mode"] = static_cast<double>(out.mode);
  state.counters["ratio"] = out.stats.degeneracy.ratio;
  state.counters["considered"] = out.stats.degeneracy.considered;
  double degraded = 0;  // a bit per degraded sector
  for (std::size_t k = 0; k < out.stats.degeneracy.sector_count; ++k) {
    if (out.stats.degeneracy.sectors[k].degraded) degraded += static_cast<double>(1u << k);
  }
  state.counters["degraded_sectors"] = degraded;
  state.counters["sector0"] = out.stats.degeneracy.sectors[0].ratio;
  state.counters["sector0_n"] = out.stats.degeneracy.sectors[0].considered;
}

void BM_Select(benchmark::State& state) {
  const bool sector = state.range(0) != 0;
  const bool smoke = state.range(1) != 0;
  const Inputs in(smoke);
  core::SelectorConfig cfg;
  cfg.mode = sector ? core::SelectorMode::kSector : core::SelectorMode::kScan;
  cfg.degeneracy.match_rule =
      state.range(2) != 0 ? core::MatchRule::kLineOfSight : core::MatchRule::kNearest;
  core::InputSelector sel(cfg, t::body_from_lidar(), t::body_from_radar());
  for (auto _ : state) {
    const core::FusionInput& out =
        sel.select(in.scan, in.radar, in.ego, in.split, in.motion, in.earlier);
    const core::FusionInput* result = &out;
    benchmark::DoNotOptimize(result);
  }
  report(state, sel.output(), in.scan.size());
}

void BM_EgoVelocityThenSelect(benchmark::State& state) {
  const bool sector = state.range(0) != 0;
  const Inputs in(false);
  core::EgoVelocityEstimator estimator{core::EgoVelocityConfig{}};
  core::SelectorConfig cfg;
  cfg.mode = sector ? core::SelectorMode::kSector : core::SelectorMode::kScan;
  cfg.degeneracy.match_rule =
      state.range(1) != 0 ? core::MatchRule::kLineOfSight : core::MatchRule::kNearest;
  core::InputSelector sel(cfg, t::body_from_lidar(), t::body_from_radar());
  core::RadarSplit split;
  for (auto _ : state) {
    const core::EgoVelocity ego = estimator.estimate(in.radar, split);
    const core::FusionInput& out = sel.select(in.scan, in.radar, ego, split, in.motion, in.earlier);
    const core::FusionInput* result = &out;
    benchmark::DoNotOptimize(result);
  }
  report(state, sel.output(), in.scan.size());
  state.counters["static"] = split.static_count;
  state.counters["dynamic"] = split.dynamic_count;
}

// Args: {sector mode, smoke, line-of-sight rule}.
BENCHMARK(BM_Select)
    ->ArgNames({"sector", "smoke", "los"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_EgoVelocityThenSelect)
    ->ArgNames({"sector", "los"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
