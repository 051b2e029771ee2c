// Time per estimate() on a typical cycle: 128 targets, 30 % of them moving, 0.05 m/s Doppler
// noise. Target: well under 0.2 ms.

#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "core/radar/ego_velocity.hpp"
#include "test/core/radar/radar_scene.hpp"

namespace lrodom::core {
namespace {

using test::kDeg;

// A few different scans, so the timing does not hinge on one lucky RANSAC run.
constexpr int kScenes = 16;

void fill(RadarScan& scan, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> azimuth(-50.0 * kDeg, 50.0 * kDeg);
  std::uniform_real_distribution<double> elevation(-15.0 * kDeg, 15.0 * kDeg);
  std::uniform_real_distribution<double> range(2.0, 90.0);
  std::uniform_real_distribution<double> object_speed(-4.0, 4.0);
  std::normal_distribution<double> noise(0.0, 0.05);
  const Eigen::Vector3d velocity(8.0, 0.4, 0.1);
  for (int k = 0; k < 128; ++k) {
    const bool moving = k % 10 < 3;
    const Eigen::Vector3d object = moving
                                       ? Eigen::Vector3d(object_speed(rng), object_speed(rng), 0.0)
                                       : Eigen::Vector3d::Zero();
    test::push(scan, test::make_target(range(rng), azimuth(rng), elevation(rng), velocity, object,
                                       moving ? 25.0 : 18.0, noise(rng)));
  }
}

void BM_EgoVelocity128Targets(benchmark::State& state) {
  auto scans = std::make_unique<RadarScan[]>(kScenes);
  std::mt19937_64 rng(7);
  for (int s = 0; s < kScenes; ++s) fill(scans[s], rng);
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  int k = 0;
  int valid = 0;
  for (auto _ : state) {
    const EgoVelocity e = estimator.estimate(scans[k], split);
    valid += e.valid() ? 1 : 0;
    benchmark::DoNotOptimize(e);
    benchmark::DoNotOptimize(split);
    k = (k + 1) % kScenes;
  }
  state.counters["valid_share"] =
      benchmark::Counter(static_cast<double>(valid) / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_EgoVelocity128Targets)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lrodom::core

BENCHMARK_MAIN();
