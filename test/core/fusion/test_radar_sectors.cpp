// Radar sectors against atan2: sector 0 the rightmost, borders every 12.5 deg over +-50 deg.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/fusion/radar_sectors.hpp"

namespace {

using namespace lrodom::core;

constexpr double kDeg = std::numbers::pi / 180.0;

std::int32_t at(const RadarSectors& s, double az_deg, double range = 10.0) {
  return s.sector_of(static_cast<float>(range * std::cos(az_deg * kDeg)),
                     static_cast<float>(range * std::sin(az_deg * kDeg)));
}

TEST(RadarSectors, DefaultLayoutByHand) {
  const RadarSectors s{SectorLayout{}};
  EXPECT_EQ(s.count(), 8u);
  EXPECT_EQ(at(s, -49.9), 0);  // rightmost
  EXPECT_EQ(at(s, -37.6), 0);
  EXPECT_EQ(at(s, -37.4), 1);
  EXPECT_EQ(at(s, -0.1), 3);
  EXPECT_EQ(at(s, 0.1), 4);
  EXPECT_EQ(at(s, 37.6), 7);
  EXPECT_EQ(at(s, 49.9), 7);  // leftmost
  EXPECT_EQ(at(s, 50.1), -1);
  EXPECT_EQ(at(s, -50.1), -1);
  EXPECT_EQ(at(s, 180.0), -1);  // behind
  EXPECT_EQ(s.sector_of(0.0f, 1.0f), -1);
}

TEST(RadarSectors, MatchesAtan2Everywhere) {
  const RadarSectors s{SectorLayout{5, 40.0 * kDeg}};
  for (int k = -900; k <= 900; ++k) {
    const double az = 0.1 * k + 0.013;  // off the borders
    const std::int32_t expect =
        std::abs(az) > 40.0 ? -1 : static_cast<std::int32_t>(std::floor((az + 40.0) / 16.0));
    EXPECT_EQ(at(s, az, 3.0 + 0.01 * (k + 900)), expect) << az;
  }
}

TEST(RadarSectors, RejectsBadLayouts) {
  EXPECT_THROW(RadarSectors(SectorLayout{0, 0.5}), std::invalid_argument);
  EXPECT_THROW(RadarSectors(SectorLayout{17, 0.5}), std::invalid_argument);
  EXPECT_THROW(RadarSectors(SectorLayout{8, 95.0 * kDeg}), std::invalid_argument);
}

}  // namespace
