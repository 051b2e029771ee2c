#include <gtest/gtest.h>

#include <stdexcept>

#include "tools/sim/radar/radar_config.hpp"

namespace lrodom::sim {
namespace {

TEST(RadarConfig, BusBoundFromWorstCaseFrames) {
  // 1 Mbit/s at 20 Hz is 50000 bits a cycle; 3/4 of it is 37500 bits, 277 frames of 135 bits,
  // so (277 - 3) / 2 = 137 targets.
  EXPECT_EQ(max_targets_on_bus(1'000'000, 20.0, 0.75), 137u);
  // 500 kbit/s at 18 Hz, the whole bus: 27777 bits, 205 frames, 101 targets.
  EXPECT_EQ(max_targets_on_bus(500'000, 18.0, 1.0), 101u);
  // A slow rate on a fast bus is capped by the 8-bit count.
  EXPECT_EQ(max_targets_on_bus(1'000'000, 1.0, 1.0), 255u);
  EXPECT_EQ(max_targets_on_bus(1'000, 20.0, 1.0), 0u);
}

TEST(RadarConfig, DefaultsAreValid) { EXPECT_NO_THROW(validate(RadarConfig{})); }

TEST(RadarConfig, RejectsTooManyTargetsForTheBus) {
  RadarConfig c;
  c.max_targets = 200;
  EXPECT_THROW(validate(c), std::invalid_argument);
  c.max_targets = 128;
  c.bus_bit_rate_bps = 500'000;
  EXPECT_THROW(validate(c), std::invalid_argument);
}

TEST(RadarConfig, RejectsBadGeometry) {
  RadarConfig c;
  c.azimuth_half_fov_rad = 0.0;
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = RadarConfig{};
  c.max_range_m = c.min_range_m;
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = RadarConfig{};
  c.elevation_half_fov_rad = 25.0 * kDegToRad;
  EXPECT_THROW(validate(c), std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::sim
