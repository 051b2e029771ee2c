#include "core/common/lidar_scan.hpp"

#include <gtest/gtest.h>

namespace lrodom::core {
namespace {

LidarPoint point(float x, std::uint32_t t) {
  return LidarPoint{x, 0.0f, 0.0f, 1.0f, t, 0, 0, EchoKind::kStrongest};
}

// Appends one point; false when the scan was full.
bool append(LidarScan& scan, const LidarPoint& p) {
  const auto room = scan.grow(1);
  if (room.empty()) return false;
  room[0] = p;
  return true;
}

TEST(LidarScan, FixedCapacityCountsOverflow) {
  LidarScan scan(3);
  EXPECT_TRUE(append(scan, point(1, 0)));
  EXPECT_TRUE(append(scan, point(2, 10)));
  EXPECT_TRUE(append(scan, point(3, 20)));
  EXPECT_FALSE(append(scan, point(4, 30)));
  EXPECT_EQ(scan.size(), 3u);
  EXPECT_EQ(scan.counters.overflow_points, 1u);
  EXPECT_EQ(scan.points()[2].x, 3.0f);
}

TEST(LidarScan, ClearKeepsCapacityAndStorage) {
  LidarScan scan(2);
  append(scan, point(1, 0));
  const LidarPoint* storage = scan.points().data();
  scan.start_ns = 5;
  scan.partial = true;
  scan.clear();
  EXPECT_TRUE(scan.empty());
  EXPECT_EQ(scan.capacity(), 2u);
  EXPECT_EQ(scan.start_ns, 0);
  EXPECT_FALSE(scan.partial);
  append(scan, point(9, 0));
  EXPECT_EQ(scan.points().data(), storage);
}

TEST(LidarScan, GrowHandsOutRoomAndCountsTheRest) {
  LidarScan scan(5);
  append(scan, point(1, 0));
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
  append(scan, point(1, 55'296));
  EXPECT_EQ(scan.point_time(0), 1'000'000'055'296);
}

TEST(LidarScan, CopyIntoSmallerScanTruncatesAndCounts) {
  LidarScan big(4);
  for (std::uint32_t i = 0; i < 4; ++i) append(big, point(static_cast<float>(i), i));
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
