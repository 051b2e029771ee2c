// The voxel-grid downsampler on a hand-built cloud (centroids and order worked out by hand,
// negative coordinates and boundaries included), on overflow and bad points, and against a
// std::map grouping of random clouds.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "core/common/lidar_point.hpp"
#include "core/lio/voxel_downsample.hpp"

namespace {

using lrodom::core::LidarPoint;
using lrodom::core::VoxelDownsampleConfig;
using lrodom::core::VoxelDownsampler;
using V3 = Eigen::Vector3f;

LidarPoint at(float x, float y, float z) {
  LidarPoint p{};
  p.x = x;
  p.y = y;
  p.z = z;
  return p;
}

// 0.5 m voxels; the comments give each point's voxel.
const std::vector<LidarPoint> kHandCloud = {
    at(0.125f, 0.125f, 0.125f),     // A (0, 0, 0)
    at(-0.125f, 0.25f, 0.0f),       // B (-1, 0, 0)
    at(0.375f, 0.25f, 0.125f),      // A
    at(std::nanf(""), 0.0f, 0.0f),  // dropped
    at(0.75f, 0.0f, 0.0f),          // C (1, 0, 0)
    at(-0.375f, 0.0f, -0.0f),       // B: -0.0 is in voxel 0
    at(0.5f, 0.25f, 0.25f),         // C: a boundary belongs to the voxel above
    at(0.875f, 0.375f, 0.125f),     // C
    at(-0.5f, -0.5f, -0.5f),        // D (-1, -1, -1)
    at(0.0f, std::numeric_limits<float>::infinity(), 0.0f),  // dropped
};

void expect_near(const V3& got, const V3& want) {
  EXPECT_NEAR(got.x(), want.x(), 1e-6f);
  EXPECT_NEAR(got.y(), want.y(), 1e-6f);
  EXPECT_NEAR(got.z(), want.z(), 1e-6f);
}

TEST(VoxelDownsample, HandBuiltCloudGivesCentroidsInFirstSeenOrder) {
  VoxelDownsampler ds(VoxelDownsampleConfig{});
  const auto s = ds.downsample(kHandCloud);
  EXPECT_EQ(s.output, 4u);
  EXPECT_EQ(s.used, 8u);
  EXPECT_EQ(s.dropped_invalid, 2u);
  EXPECT_EQ(s.dropped_overflow, 0u);
  const auto out = ds.points();
  ASSERT_EQ(out.size(), 4u);
  expect_near(out[0], {0.25f, 0.1875f, 0.125f});
  expect_near(out[1], {-0.25f, 0.125f, 0.0f});
  expect_near(out[2], {2.125f / 3.0f, 0.625f / 3.0f, 0.375f / 3.0f});
  expect_near(out[3], {-0.5f, -0.5f, -0.5f});
}

TEST(VoxelDownsample, OverflowDropsNewVoxelsButStillAveragesStartedOnes) {
  VoxelDownsampler ds(VoxelDownsampleConfig{0.5f, 2});
  const auto s = ds.downsample(kHandCloud);
  EXPECT_EQ(s.output, 2u);
  EXPECT_EQ(s.used, 4u);              // A's two and B's two
  EXPECT_EQ(s.dropped_overflow, 4u);  // C's three and D
  EXPECT_EQ(s.dropped_invalid, 2u);
  ASSERT_EQ(ds.points().size(), 2u);
  expect_near(ds.points()[0], {0.25f, 0.1875f, 0.125f});
  expect_near(ds.points()[1], {-0.25f, 0.125f, 0.0f});
}

TEST(VoxelDownsample, EmptyScan) {
  VoxelDownsampler ds(VoxelDownsampleConfig{});
  ds.downsample(kHandCloud);
  const auto s = ds.downsample({});
  EXPECT_EQ(s.output, 0u);
  EXPECT_TRUE(ds.points().empty());
}

using Key3 = std::tuple<int, int, int>;

std::vector<LidarPoint> random_scan(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> wide(-30.0f, 30.0f);
  std::uniform_real_distribution<float> near(-4.0f, 4.0f);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  std::vector<LidarPoint> pts;
  for (std::size_t i = 0; i < n; ++i) {
    // Sparse far points and a dense patch of ground, as a scan has.
    if (i % 3 == 0) {
      pts.push_back(at(wide(rng), wide(rng), 0.2f * wide(rng)));
    } else {
      pts.push_back(at(near(rng), near(rng), -1.8f + noise(rng)));
    }
  }
  return pts;
}

TEST(VoxelDownsample, MatchesAnOrderedGroupingOfRandomScans) {
  const float voxel = 0.5f;
  VoxelDownsampler ds(VoxelDownsampleConfig{voxel, 60000});
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const auto scan = random_scan(29000, seed);
    // Truth: voxels in first-seen order, centroids summed in double.
    std::map<Key3, std::size_t> index;
    std::vector<Eigen::Vector3d> sums;
    std::vector<int> counts;
    for (const LidarPoint& p : scan) {
      const auto f = [voxel](float v) { return static_cast<int>(std::floor(v / voxel)); };
      const auto [it, added] = index.emplace(Key3{f(p.x), f(p.y), f(p.z)}, sums.size());
      if (added) {
        sums.emplace_back(0.0, 0.0, 0.0);
        counts.push_back(0);
      }
      sums[it->second] += Eigen::Vector3d{p.x, p.y, p.z};
      ++counts[it->second];
    }
    const auto s = ds.downsample(scan);
    EXPECT_EQ(s.used, scan.size());
    ASSERT_EQ(ds.points().size(), sums.size());
    EXPECT_LT(sums.size(), scan.size() / 2);  // the dense patch did merge
    for (std::size_t i = 0; i < sums.size(); ++i) {
      const Eigen::Vector3d want = sums[i] / counts[i];
      const V3 got = ds.points()[i];
      for (int a = 0; a < 3; ++a) ASSERT_NEAR(got[a], want[a], 1e-4) << "voxel " << i;
    }
  }
}

TEST(VoxelDownsample, SameScanSameOutputAfterOtherScans) {
  VoxelDownsampler ds(VoxelDownsampleConfig{});
  const auto a = random_scan(5000, 7);
  const auto b = random_scan(8000, 8);
  ds.downsample(a);
  const std::vector<V3> first(ds.points().begin(), ds.points().end());
  ds.downsample(b);
  ds.downsample(a);
  EXPECT_EQ(std::vector<V3>(ds.points().begin(), ds.points().end()), first);
}

TEST(VoxelDownsampleConfig, EachBadKeyIsNamed) {
  const auto message = [](const VoxelDownsampleConfig& c) -> std::string {
    try {
      VoxelDownsampler ds(c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(message({-0.5f, 100}).rfind("voxel_downsample.voxel_size_m: -0.5 ", 0), 0u);
  EXPECT_EQ(message({std::numeric_limits<float>::infinity(), 100})
                .rfind("voxel_downsample.voxel_size_m: inf ", 0),
            0u);
  EXPECT_EQ(message({0.5f, 0}).rfind("voxel_downsample.max_voxels: 0 ", 0), 0u);
  EXPECT_EQ(message({}), "accepted");
}

}  // namespace
