// Ray casting speed over a carpark-like world of about 500 primitives, with VLP-16-like rays from
// a vehicle driving a loop through it. The simulator casts about 7 million LiDAR rays per carpark
// run and has 60 s for everything, so this wants well over 1 M rays/s on one core.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "tools/sim/world/world.hpp"

namespace lrodom::sim {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

World carpark() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  const Material concrete{60, 10.0f, 0.0f};
  const Material car_paint{140, 10.0f, 0.0f};
  const Material metal{200, 5.0f, 0.0f};
  const Material bark{40, -10.0f, 0.0f};
  const Material leaves{50, -15.0f, 0.5f};
  std::vector<Solid> solids;
  // Four buildings around a 120 m x 80 m lot, and kerbs along the aisles.
  solids.push_back({make_box({0, 50, 6}, {130, 12, 12}, 0.0f), concrete});
  solids.push_back({make_box({0, -50, 5}, {130, 12, 10}, 0.0f), concrete});
  solids.push_back({make_box({70, 0, 8}, {12, 90, 16}, 0.02f), concrete});
  solids.push_back({make_box({-70, 0, 4}, {12, 90, 8}, -0.03f), concrete});
  for (int row = 0; row < 5; ++row) {
    const float y = -30.0f + 12.0f * static_cast<float>(row);
    solids.push_back({make_box({0, y, 0.07f}, {95, 0.3f, 0.15f}, 0.0f), concrete});
    // Parked cars on both sides of each kerb, about 60 % of the bays taken: body and cabin.
    for (int bay = 0; bay < 30; ++bay) {
      for (float side : {-3.0f, 3.0f}) {
        if (unit(rng) > 0.6f) continue;
        const float x = -45.0f + 3.0f * static_cast<float>(bay);
        const float yaw = kPi / 2.0f + 0.1f * (unit(rng) - 0.5f);
        solids.push_back({make_box({x, y + side, 0.6f}, {4.5f, 1.8f, 0.9f}, yaw), car_paint});
        solids.push_back({make_box({x, y + side, 1.3f}, {2.5f, 1.6f, 0.6f}, yaw), car_paint});
      }
    }
  }
  // Light poles and trees along the edges.
  for (int i = 0; i < 30; ++i) {
    const float x = -55.0f + 110.0f * unit(rng);
    const float y = -40.0f + 80.0f * unit(rng);
    solids.push_back({Cylinder{{x, y, -0.5f}, 0.1f, 8.0f}, metal});
  }
  for (int i = 0; i < 30; ++i) {
    const float x = -60.0f + 120.0f * unit(rng);
    const float y = (i % 2 == 0 ? 40.0f : -40.0f) + 3.0f * (unit(rng) - 0.5f);
    solids.push_back({Cylinder{{x, y, -0.5f}, 0.2f, 4.0f}, bark});
    solids.push_back({Ellipsoid{{x, y, 5.0f}, {2.0f, 2.0f, 2.5f}}, leaves});
    solids.push_back({Ellipsoid{{x + 3.0f, y, 0.5f}, {1.0f, 0.8f, 0.7f}}, leaves});
  }
  HeightField ground{.base_height = 0.0f,
                     .slope_x = 0.005f,
                     .slope_y = -0.003f,
                     .waves = {{0.15f, 0.05f, 0.02f, 0.0f}, {0.05f, -0.02f, 0.11f, 1.0f}}};
  return World(Ground{std::move(ground), concrete}, std::move(solids));
}

// A revolution's worth of VLP-16 rays (16 beams from -15 to +15 deg, 0.2 deg azimuth steps) from
// each of several poses along the aisle, 1.8 m above the ground.
std::vector<Ray> lidar_rays() {
  std::vector<Ray> rays;
  for (int pose = 0; pose < 8; ++pose) {
    const Eigen::Vector3f origin(-40.0f + 10.0f * static_cast<float>(pose), -24.0f, 1.8f);
    for (int step = 0; step < 1800; ++step) {
      const float azimuth = 2.0f * kPi * static_cast<float>(step) / 1800.0f;
      for (int beam = 0; beam < 16; ++beam) {
        const float elevation = (-15.0f + 2.0f * static_cast<float>(beam)) * kPi / 180.0f;
        rays.push_back({origin,
                        {std::cos(elevation) * std::cos(azimuth),
                         std::cos(elevation) * std::sin(azimuth), std::sin(elevation)}});
      }
    }
  }
  return rays;
}

void BM_Cast(benchmark::State& state) {
  const World world = carpark();
  const std::vector<Ray> rays = lidar_rays();
  std::int64_t hits = 0;
  for (auto _ : state) {
    for (const Ray& ray : rays) hits += world.cast(ray, 100.0f).has_value();
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
  state.counters["primitives"] = static_cast<double>(world.solids().size() + 1);
  state.counters["hit_fraction"] =
      static_cast<double>(hits) / static_cast<double>(state.iterations() * rays.size());
}
BENCHMARK(BM_Cast)->Unit(benchmark::kMillisecond);

void BM_CastAll(benchmark::State& state) {
  const World world = carpark();
  const std::vector<Ray> rays = lidar_rays();
  std::array<Hit, 8> buffer{};
  std::int64_t crossings = 0;
  for (auto _ : state) {
    for (const Ray& ray : rays) {
      crossings += static_cast<std::int64_t>(world.cast_all(ray, 100.0f, buffer));
    }
  }
  benchmark::DoNotOptimize(crossings);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rays.size()));
}
BENCHMARK(BM_CastAll)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace lrodom::sim

BENCHMARK_MAIN();
