// Time of the odometry's per-scan map work on the fusion tests' synthetic street (a VLP-16 turn,
// about 29,000 points): downsampling the scan, inserting 3,000 downsampled world points into a
// map in its steady state along a drive, 3,000 queries for 5 neighbours on a map of about
// 100,000 points, and an eviction sweep over that map.

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "core/common/lidar_scan.hpp"
#include "core/lio/voxel_downsample.hpp"
#include "core/lio/voxel_map.hpp"
#include "test/core/fusion/synthetic_scene.hpp"

namespace {

namespace core = lrodom::core;
namespace t = lrodom::test;

constexpr std::size_t kScanPoints = 3000;

struct Street {
  core::LidarScan scan{30000};
  core::VoxelDownsampler downsampler{core::VoxelDownsampleConfig{}};
  std::vector<Eigen::Vector3f> body;  // kScanPoints downsampled points, spread over the turn

  Street() {
    const t::Scene scene;
    t::vlp16_scan(scene, 1813, scan);
    downsampler.downsample(scan.points());
    const auto all = downsampler.points();
    for (std::size_t i = 0; i < kScanPoints; ++i) body.push_back(all[i * all.size() / kScanPoints]);
  }

  // The vehicle k scans into a drive at 8 m/s with a slow turn.
  static Eigen::Isometry3f pose(int k) {
    Eigen::Isometry3f p = Eigen::Isometry3f::Identity();
    p.translation() = Eigen::Vector3f{0.8f * static_cast<float>(k), 0.0f, 0.0f};
    p.linear() = Eigen::AngleAxisf(0.002f * static_cast<float>(k), Eigen::Vector3f::UnitZ())
                     .toRotationMatrix();
    return p;
  }

  void to_world(int k, std::vector<Eigen::Vector3f>& out) const {
    const Eigen::Isometry3f p = pose(k);
    out.resize(body.size());
    for (std::size_t i = 0; i < body.size(); ++i) out[i] = p * body[i];
  }

  // Drives until the map holds `points` points (no eviction: the first 100 m are within range).
  int build(core::VoxelMap& map, std::size_t points) const {
    std::vector<Eigen::Vector3f> world;
    int k = 0;
    while (map.point_count() < points) {
      to_world(k++, world);
      map.insert(world);
    }
    return k;
  }
};

void BM_Downsample(benchmark::State& state) {
  Street street;
  core::DownsampleStats s;
  for (auto _ : state) {
    s = street.downsampler.downsample(street.scan.points());
    benchmark::DoNotOptimize(s);
  }
  state.counters["points_in"] = static_cast<double>(street.scan.size());
  state.counters["points_out"] = s.output;
}

void BM_InsertScan(benchmark::State& state) {
  const Street street;
  core::VoxelMap map(core::VoxelMapConfig{});
  int k = street.build(map, 100000);
  std::vector<Eigen::Vector3f> world;
  core::MapInsertStats total;
  std::int64_t scans = 0;
  for (auto _ : state) {
    state.PauseTiming();
    map.evict_far_from(Street::pose(k).translation());
    street.to_world(k++, world);
    state.ResumeTiming();
    const core::MapInsertStats s = map.insert(world);
    benchmark::DoNotOptimize(s);
    total.inserted += s.inserted;
    total.rejected_too_close += s.rejected_too_close;
    total.rejected_voxel_full += s.rejected_voxel_full;
    total.rejected_map_full += s.rejected_map_full;
    ++scans;
  }
  const auto per_scan = [&](std::uint32_t n) {
    return static_cast<double>(n) / static_cast<double>(scans);
  };
  state.counters["inserted"] = per_scan(total.inserted);
  state.counters["too_close"] = per_scan(total.rejected_too_close);
  state.counters["voxel_full"] = per_scan(total.rejected_voxel_full);
  state.counters["map_full"] = per_scan(total.rejected_map_full);
  state.counters["map_points"] = static_cast<double>(map.point_count());
  state.counters["map_voxels"] = static_cast<double>(map.voxel_count());
}

void BM_Knn5(benchmark::State& state) {
  const Street street;
  core::VoxelMap map(core::VoxelMapConfig{});
  const int k = street.build(map, 100000);
  // Queries: the last scan's points a little off the map, as before the filter converges.
  std::vector<Eigen::Vector3f> queries;
  street.to_world(k - 1, queries);
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0.0f, 0.05f);
  for (auto& q : queries) q += Eigen::Vector3f{noise(rng), noise(rng), noise(rng)};
  core::MapNeighbour out[5];
  std::size_t planes = 0;
  for (auto _ : state) {
    planes = 0;
    for (const Eigen::Vector3f& q : queries) {
      const std::size_t n = map.knn(q, 5, std::sqrt(5.0f), out);
      planes += n == 5 ? 1 : 0;
      benchmark::DoNotOptimize(out[0]);
    }
  }
  state.counters["queries"] = static_cast<double>(queries.size());
  state.counters["with_5"] = static_cast<double>(planes);
  state.counters["map_points"] = static_cast<double>(map.point_count());
  state.counters["map_voxels"] = static_cast<double>(map.voxel_count());
}

void BM_EvictSweep(benchmark::State& state) {
  const Street street;
  core::VoxelMapConfig config;
  config.sweep_travel_m = 0.0f;  // a full sweep on every call
  core::VoxelMap map(config);
  const int k = street.build(map, 100000);
  const Eigen::Vector3f position = Street::pose(k - 1).translation();
  for (auto _ : state) {
    const core::MapEvictStats s = map.evict_far_from(position);
    benchmark::DoNotOptimize(s);
  }
  state.counters["map_voxels"] = static_cast<double>(map.voxel_count());
}

BENCHMARK(BM_Downsample)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_InsertScan)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Knn5)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_EvictSweep)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace

BENCHMARK_MAIN();
