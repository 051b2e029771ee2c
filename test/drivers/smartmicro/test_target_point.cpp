// Polar to Cartesian in the radar frame, against values worked out by hand with
// x = r cos(el) cos(az), y = r cos(el) sin(az), z = r sin(el).

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <numbers>

#include "drivers/smartmicro/target_point.hpp"

namespace lrodom::drivers::smartmicro {
namespace {

constexpr float deg(double d) { return static_cast<float>(d * std::numbers::pi / 180.0); }

TargetPartA part_a(float range_m, double azimuth_deg, float speed_mps = 0.0F) {
  return {range_m, deg(azimuth_deg), speed_mps};
}

TargetPartB part_b(double elevation_deg, float rcs = 0.0F, float power = 0.0F, float noise = 0.0F) {
  return {rcs, power, noise, deg(elevation_deg)};
}

TEST(SmartmicroTargetPoint, StraightAhead) {
  const core::RadarPoint p = to_radar_point(part_a(10.0F, 0.0), part_b(0.0), false);
  EXPECT_NEAR(p.x, 10.0, 1e-6);
  EXPECT_NEAR(p.y, 0.0, 1e-6);
  EXPECT_NEAR(p.z, 0.0, 1e-6);
}

// r 20 m, az +40 deg (left), el +4 deg: cos 4 = 0.997564, cos 40 = 0.766044, sin 40 = 0.642788,
// sin 4 = 0.069756 -> x = 20 * 0.997564 * 0.766044 = 15.2836, y = 20 * 0.997564 * 0.642788
// = 12.8244, z = 20 * 0.069756 = 1.3951.
TEST(SmartmicroTargetPoint, LeftAndUp) {
  const core::RadarPoint p = to_radar_point(part_a(20.0F, 40.0), part_b(4.0), false);
  EXPECT_NEAR(p.x, 15.2836, 1e-4);
  EXPECT_NEAR(p.y, 12.8244, 1e-4);
  EXPECT_NEAR(p.z, 1.3951, 1e-4);
  EXPECT_NEAR(p.azimuth_rad, deg(40.0), 1e-6);
  EXPECT_NEAR(p.elevation_rad, deg(4.0), 1e-6);
}

// r 50 m, az -72 deg (right), el -8 deg: cos 8 = 0.990268, cos 72 = 0.309017, sin 72 = 0.951057,
// sin 8 = 0.139173 -> x = 50 * 0.990268 * 0.309017 = 15.3005, y = -50 * 0.990268 * 0.951057
// = -47.0900, z = -50 * 0.139173 = -6.9587.
TEST(SmartmicroTargetPoint, RightAndDown) {
  const core::RadarPoint p = to_radar_point(part_a(50.0F, -72.0), part_b(-8.0), false);
  EXPECT_NEAR(p.x, 15.3005, 1e-4);
  EXPECT_NEAR(p.y, -47.0900, 1e-4);
  EXPECT_NEAR(p.z, -6.9587, 1e-4);
}

// The flip mirrors the point in the x-z plane and reports the mirrored azimuth.
TEST(SmartmicroTargetPoint, FlippedAzimuth) {
  const core::RadarPoint p = to_radar_point(part_a(20.0F, 40.0), part_b(4.0), true);
  EXPECT_NEAR(p.x, 15.2836, 1e-4);
  EXPECT_NEAR(p.y, -12.8244, 1e-4);
  EXPECT_NEAR(p.z, 1.3951, 1e-4);
  EXPECT_NEAR(p.azimuth_rad, deg(-40.0), 1e-6);
}

// The golden target from bytes to point: r 7.08 m, az -27.2 deg, el 3.68 deg; cos 3.68 = 0.997938,
// cos 27.2 = 0.889416, sin 27.2 = 0.457098, sin 3.68 = 0.064184 -> x = 7.08 * 0.997938 * 0.889416
// = 6.2841, y = -7.08 * 0.997938 * 0.457098 = -3.2296, z = 7.08 * 0.064184 = 0.4544. SNR = power
// 133 - noise 95 = 38 dB; RCS -4.2 dBsm; speed 0.
TEST(SmartmicroTargetPoint, GoldenTarget) {
  constexpr std::array<std::uint8_t, 8> kA{0x62, 0xC1, 0x40, 0x55, 0x03, 0xD8, 0x0D, 0x00};
  constexpr std::array<std::uint8_t, 8> kB{0x6D, 0x0A, 0x7D, 0x01, 0x60, 0xCB, 0x01, 0x00};
  const core::RadarPoint p =
      to_radar_point(decode_target_part_a(kA, TargetLayout::kV5), decode_target_part_b(kB), false);
  EXPECT_NEAR(p.x, 6.2841, 1e-4);
  EXPECT_NEAR(p.y, -3.2296, 1e-4);
  EXPECT_NEAR(p.z, 0.4544, 1e-4);
  EXPECT_NEAR(p.range_m, 7.08, 1e-6);
  EXPECT_NEAR(p.rcs_dbsm, -4.2, 1e-6);
  EXPECT_EQ(p.snr_db, 38.0F);
  EXPECT_NEAR(p.radial_speed_mps, 0.0, 1e-6);
}

TEST(SmartmicroTargetPoint, KeepsSpeedRcsAndSnr) {
  const core::RadarPoint p =
      to_radar_point(part_a(5.0F, 0.0, -3.5F), part_b(0.0, 12.4F, 80.0F, 27.5F), false);
  EXPECT_EQ(p.radial_speed_mps, -3.5F);
  EXPECT_EQ(p.rcs_dbsm, 12.4F);
  EXPECT_EQ(p.snr_db, 52.5F);
}

}  // namespace
}  // namespace lrodom::drivers::smartmicro
