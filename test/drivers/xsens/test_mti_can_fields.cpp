// The MTi field decoders against payloads written out by hand from the CAN interface's scaling:
// big-endian int16, rate of turn 2^-9 rad/s, acceleration 2^-8 m/s^2, quaternion 2^-15.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "drivers/xsens/mti_can_fields.hpp"

namespace {

namespace xs = lrodom::drivers::xsens;
using Bytes = std::vector<std::uint8_t>;

TEST(MtiCanFields, SampleTimeIsBigEndianU32) {
  // 123456 ticks = 0x0001E240 = 12.3456 s at 100 us per tick.
  EXPECT_EQ(xs::decode_sample_time(Bytes{0x00, 0x01, 0xE2, 0x40}), 123456u);
  EXPECT_EQ(xs::decode_sample_time(Bytes{0x12, 0x34, 0x56, 0x78}), 0x12345678u);
  EXPECT_EQ(xs::decode_sample_time(Bytes{0xFF, 0xFF, 0xFF, 0xFF}), 4294967295u);
  EXPECT_EQ(xs::kSampleTimeTickNs, 100'000);
}

TEST(MtiCanFields, GroupCounterStatusWordAndError) {
  EXPECT_EQ(xs::decode_group_counter(Bytes{0x12, 0x34}), 0x1234u);
  EXPECT_EQ(xs::decode_group_counter(Bytes{0xFF, 0xFE}), 65534u);
  EXPECT_EQ(xs::decode_status_word(Bytes{0x80, 0x00, 0x00, 0x03}), 0x80000003u);
  EXPECT_EQ(xs::decode_error(Bytes{0x07}), 7u);
}

TEST(MtiCanFields, RateOfTurnScaleSignAndAxisOrder) {
  // z = +1 rad/s = 512 = 0x0200 in the third slot.
  EXPECT_EQ(xs::decode_rate_of_turn(Bytes{0x00, 0x00, 0x00, 0x00, 0x02, 0x00}),
            (std::array<double, 3>{0.0, 0.0, 1.0}));
  // z = -1 rad/s = -512 = 0xFE00.
  EXPECT_EQ(xs::decode_rate_of_turn(Bytes{0x00, 0x00, 0x00, 0x00, 0xFE, 0x00}),
            (std::array<double, 3>{0.0, 0.0, -1.0}));
  // x = 0x0100 = 256 -> 0.5 (bytes swapped would read 1/512); y = 0xFFFF = -1 -> -1/512;
  // z = 0x7FFF = 32767 -> 63.998046875, the positive full scale.
  EXPECT_EQ(xs::decode_rate_of_turn(Bytes{0x01, 0x00, 0xFF, 0xFF, 0x7F, 0xFF}),
            (std::array<double, 3>{0.5, -0.001953125, 63.998046875}));
  // 0x8000 = -32768 -> -64 rad/s, the negative full scale.
  EXPECT_EQ(xs::decode_rate_of_turn(Bytes{0x80, 0x00, 0x00, 0x01, 0x00, 0x00}),
            (std::array<double, 3>{-64.0, 0.001953125, 0.0}));
}

TEST(MtiCanFields, AccelerationScaleAndSign) {
  // 9.81 m/s^2 * 256 = 2511.36; the sensor sends the nearest integer, 2511 = 0x09CF, which
  // reads back as 2511 / 256 = 9.80859375 (one LSB is 3.9 mm/s^2).
  EXPECT_EQ(xs::decode_acceleration(Bytes{0x00, 0x00, 0x00, 0x00, 0x09, 0xCF}),
            (std::array<double, 3>{0.0, 0.0, 9.80859375}));
  // -2511 = 0xF631.
  EXPECT_EQ(xs::decode_acceleration(Bytes{0xF6, 0x31, 0x00, 0x00, 0x00, 0x00}),
            (std::array<double, 3>{-9.80859375, 0.0, 0.0}));
  // y = 0x0001 -> 1/256 = 0.00390625; z = 0x8000 -> -128.
  EXPECT_EQ(xs::decode_acceleration(Bytes{0x00, 0x00, 0x00, 0x01, 0x80, 0x00}),
            (std::array<double, 3>{0.0, 0.00390625, -128.0}));
}

TEST(MtiCanFields, QuaternionOrderIsWxyz) {
  // w = 0x7FFF = 32767/32768 (int16 cannot hold +1), x = 0x4000 = 0.5, y = 0xC000 = -0.5,
  // z = 0x8000 = -1.
  EXPECT_EQ(xs::decode_quaternion(Bytes{0x7F, 0xFF, 0x40, 0x00, 0xC0, 0x00, 0x80, 0x00}),
            (std::array<double, 4>{0.999969482421875, 0.5, -0.5, -1.0}));
}

TEST(MtiCanFields, EveryOtherLengthIsRefused) {
  for (std::size_t n = 0; n <= 8; ++n) {
    const Bytes b(n, 0x11);
    EXPECT_EQ(xs::decode_error(b).has_value(), n == 1) << n;
    EXPECT_EQ(xs::decode_sample_time(b).has_value(), n == 4) << n;
    EXPECT_EQ(xs::decode_group_counter(b).has_value(), n == 2) << n;
    EXPECT_EQ(xs::decode_status_word(b).has_value(), n == 4) << n;
    EXPECT_EQ(xs::decode_quaternion(b).has_value(), n == 8) << n;
    EXPECT_EQ(xs::decode_rate_of_turn(b).has_value(), n == 6) << n;
    EXPECT_EQ(xs::decode_acceleration(b).has_value(), n == 6) << n;
  }
}

}  // namespace
