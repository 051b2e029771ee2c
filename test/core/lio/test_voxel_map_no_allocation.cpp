// The local map and the downsampler allocate nothing once built: this binary replaces the
// global operator new to count calls over 500 simulated scans of the odometry's map work
// (downsample a VLP-16-sized scan, query 5 neighbours of every downsampled point in the world
// frame, insert, evict) along a 400 m drive, so that voxels are created, refused when full,
// and evicted throughout.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/common/lidar_scan.hpp"
#include "core/lio/voxel_downsample.hpp"
#include "core/lio/voxel_map.hpp"
#include "test/core/fusion/synthetic_scene.hpp"
#include "test/support/counting_operator_new.hpp"

namespace {

namespace core = lrodom::core;
namespace t = lrodom::test;

TEST(VoxelMapAllocation, NoneOver500Scans) {
  const t::Scene scene;
  core::LidarScan full(30000);
  t::vlp16_scan(scene, 1813, full);
  ASSERT_GT(full.size(), 28000u);
  // Every other scan has a quarter of its points hidden, so the sizes vary.
  core::LidarScan partial(30000);
  for (std::size_t i = 0; i < full.size(); ++i) {
    if (i % 4 != 0) partial.grow(1)[0] = full.points()[i];
  }
  const core::LidarScan* scans[] = {&full, &partial};

  core::VoxelDownsampler downsampler(core::VoxelDownsampleConfig{});
  core::VoxelMap map(core::VoxelMapConfig{});
  // A map too small for the drive, so that the refusal path runs every scan.
  core::VoxelMapConfig small_config;
  small_config.max_voxels = 3000;
  core::VoxelMap small(small_config);
  std::vector<Eigen::Vector3f> world(downsampler.config().max_voxels);
  core::MapNeighbour neighbours[5];

  std::uint64_t planes = 0;
  std::uint64_t evicted = 0;
  std::uint64_t refused = 0;
  const auto cycle = [&](int k) {
    // The yard's street, driven at 8 m/s (0.8 m per scan) with a slow turn.
    Eigen::Isometry3f world_from_body = Eigen::Isometry3f::Identity();
    world_from_body.translation() = Eigen::Vector3f{0.8f * static_cast<float>(k), 0.0f, 0.0f};
    world_from_body.linear() =
        Eigen::AngleAxisf(0.002f * static_cast<float>(k), Eigen::Vector3f::UnitZ())
            .toRotationMatrix();
    const core::DownsampleStats ds = downsampler.downsample(scans[k % 2]->points());
    const auto body = downsampler.points();
    for (std::size_t i = 0; i < ds.output; ++i) world[i] = world_from_body * body[i];
    const std::span<const Eigen::Vector3f> scan_world(world.data(), ds.output);
    for (const Eigen::Vector3f& q : scan_world) {
      const std::size_t n = map.knn(q, 5, std::sqrt(5.0f), neighbours);
      if (n == 5) ++planes;
      small.knn(q, 5, std::sqrt(5.0f), neighbours);
    }
    map.insert(scan_world);
    refused += small.insert(scan_world).rejected_map_full;
    evicted += map.evict_far_from(world_from_body.translation()).voxels_evicted;
    small.evict_far_from(world_from_body.translation());
  };
  for (int k = 0; k < 4; ++k) cycle(k);  // warm-up
  planes = evicted = refused = 0;
  const std::uint64_t before = lrodom::test::allocations();
  for (int k = 4; k < 504; ++k) cycle(k);
  const std::uint64_t after = lrodom::test::allocations();
  EXPECT_EQ(after - before, 0u);
  EXPECT_GT(before, 0u);  // the counter does count: building the scene allocated
  // Every path was exercised: matches found, voxels evicted, new voxels refused.
  EXPECT_GT(planes, 500u * 1000u);
  EXPECT_GT(evicted, 10000u);
  EXPECT_GT(refused, 10000u);
}

}  // namespace
