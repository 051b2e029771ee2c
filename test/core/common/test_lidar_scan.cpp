#include "core/common/lidar_scan.hpp"

#include <gtest/gtest.h>

namespace lrodom::core {
namespace {

LidarPoint point(float x, std::uint32_t t) {
  return LidarPoint{x, 0.0f, 0.0f, 1.0f, t, 0, 0, EchoKind::kStrongest};
}

TEST(LidarScan, FixedCapacityCountsOverflow) {
  LidarScan scan(3);
  EXPECT_TRUE(scan.push_back(point(1, 0)));
  EXPECT_TRUE(scan.push_back(point(2, 10)));
  EXPECT_TRUE(scan.push_back(point(3, 20)));
  EXPECT_FALSE(scan.push_back(point(4, 30)));
  EXPECT_EQ(scan.size(), 3u);
  EXPECT_EQ(scan.counters.overflow_points, 1u);
  EXPECT_EQ(scan.points()[2].x, 3.0f);
}

TEST(LidarScan, ClearKeepsCapacityAndStorage) {
  LidarScan scan(2);
  scan.push_back(point(1, 0));
  const LidarPoint* storage = scan.points().data();
  scan.start_ns = 5;
  scan.partial = true;
  scan.clear();
  EXPECT_TRUE(scan.empty());
  EXPECT_EQ(scan.capacity(), 2u);
  EXPECT_EQ(scan.start_ns, 0);
  EXPECT_FALSE(scan.partial);
  scan.push_back(point(9, 0));
  EXPECT_EQ(scan.points().data(), storage);
}

TEST(LidarScan, GrowHandsOutRoomAndCountsTheRest) {
  LidarScan scan(5);
  scan.push_back(point(1, 0));
  auto first = scan.grow(3);
  ASSERT_EQ(first.size(), 3u);
  for (auto& p : first) p = point(2, 1);
  auto second = scan.grow(4);
  EXPECT_EQ(second.size(), 1u);
  EXPECT_EQ(scan.size(), 5u);
  EXPECT_EQ(scan.counters.overflow_points, 3u);
  EXPECT_EQ(scan.points()[3].x, 2.0f);
}

TEST(LidarScan, PointTimeIsStartPlusOffset) {
  LidarScan scan(1);
  scan.start_ns = 1'000'000'000'000;
  scan.push_back(point(1, 55'296));
  EXPECT_EQ(scan.point_time(0), 1'000'000'055'296);
}

TEST(LidarScan, CopyIntoSmallerScanTruncatesAndCounts) {
  LidarScan big(4);
  for (std::uint32_t i = 0; i < 4; ++i) big.push_back(point(static_cast<float>(i), i));
  big.sequence = 7;
  big.model = LidarModel::kVlp16;
  LidarScan small(2);
  small.copy_from(big);
  EXPECT_EQ(small.size(), 2u);
  EXPECT_EQ(small.sequence, 7u);
  EXPECT_EQ(small.model, LidarModel::kVlp16);
  EXPECT_EQ(small.counters.overflow_points, 2u);
}

}  // namespace
}  // namespace lrodom::core
