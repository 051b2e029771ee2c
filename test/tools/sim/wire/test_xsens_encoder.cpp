#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <limits>

#include "drivers/xsens/mti_can_fields.hpp"
#include "tools/sim/wire/xsens_encoder.hpp"

namespace lrodom::sim {
namespace {

namespace xsens = drivers::xsens;
using drivers::can::CanFrame;

std::array<std::uint8_t, 8> bytes_of(const CanFrame& f) {
  std::array<std::uint8_t, 8> out{};
  for (std::size_t i = 0; i < f.len; ++i) out[i] = f.data[i];
  return out;
}

TEST(XsensEncoder, CountersAndStatusAreBigEndian) {
  const CanFrame t = encode_xsens_sample_time(0x12345678);
  EXPECT_EQ(t.id, 0x005u);
  EXPECT_EQ(t.len, 4);
  EXPECT_EQ(bytes_of(t), (std::array<std::uint8_t, 8>{0x12, 0x34, 0x56, 0x78}));
  EXPECT_EQ(xsens::decode_sample_time(t.bytes()), 0x12345678u);

  const CanFrame g = encode_xsens_group_counter(0xBEEF);
  EXPECT_EQ(g.id, 0x006u);
  EXPECT_EQ(bytes_of(g), (std::array<std::uint8_t, 8>{0xBE, 0xEF}));
  EXPECT_EQ(xsens::decode_group_counter(g.bytes()), 0xBEEF);

  const CanFrame s = encode_xsens_status_word(0x00000003, 0x111);
  EXPECT_EQ(s.id, 0x111u);
  EXPECT_EQ(xsens::decode_status_word(s.bytes()), 3u);
}

TEST(XsensEncoder, RateOfTurnHandComputed) {
  // 1 rad/s = 512 = 0x0200; -0.5 rad/s = -256 = 0xFF00; 0.0019 rad/s = 0.97 counts: 1.
  const CanFrame f = encode_xsens_rate_of_turn({1.0, -0.5, 0.0019});
  EXPECT_EQ(f.id, 0x032u);
  EXPECT_EQ(f.len, 6);
  EXPECT_EQ(bytes_of(f), (std::array<std::uint8_t, 8>{0x02, 0x00, 0xFF, 0x00, 0x00, 0x01}));
  const auto w = xsens::decode_rate_of_turn(f.bytes());
  ASSERT_TRUE(w);
  EXPECT_DOUBLE_EQ((*w)[0], 1.0);
  EXPECT_DOUBLE_EQ((*w)[1], -0.5);
  EXPECT_DOUBLE_EQ((*w)[2], 1.0 / 512.0);
}

TEST(XsensEncoder, AccelerationHandComputed) {
  // 9.81 m/s^2 x 256 = 2511.36: 2511 = 0x09CF; -0.01 x 256 = -2.56: -3 = 0xFFFD.
  const CanFrame f = encode_xsens_acceleration({0.0, -0.01, 9.81});
  EXPECT_EQ(f.id, 0x034u);
  EXPECT_EQ(bytes_of(f), (std::array<std::uint8_t, 8>{0x00, 0x00, 0xFF, 0xFD, 0x09, 0xCF}));
  const auto a = xsens::decode_acceleration(f.bytes());
  ASSERT_TRUE(a);
  EXPECT_DOUBLE_EQ((*a)[1], -3.0 / 256.0);
  EXPECT_DOUBLE_EQ((*a)[2], 2511.0 / 256.0);
}

TEST(XsensEncoder, QuaternionSaturatesAtOne) {
  // w = 1 would be 32768, one past int16: it is sent as 32767 = 0x7FFF. -1 fits: 0x8000.
  // 0.5 = 16384 = 0x4000; -0.25 = 0xE000.
  const CanFrame f = encode_xsens_quaternion({1.0, -1.0, 0.5, -0.25});
  EXPECT_EQ(f.id, 0x021u);
  EXPECT_EQ(f.len, 8);
  EXPECT_EQ(bytes_of(f),
            (std::array<std::uint8_t, 8>{0x7F, 0xFF, 0x80, 0x00, 0x40, 0x00, 0xE0, 0x00}));
  const auto q = xsens::decode_quaternion(f.bytes());
  ASSERT_TRUE(q);
  EXPECT_DOUBLE_EQ((*q)[0], 32767.0 / 32768.0);
  EXPECT_DOUBLE_EQ((*q)[1], -1.0);
}

TEST(XsensEncoder, OutOfRangeSaturatesAndNanIsZero) {
  // +-64 rad/s is the field's full scale; 100 rad/s saturates to 32767, -100 to -32768.
  const CanFrame f =
      encode_xsens_rate_of_turn({100.0, -100.0, std::numeric_limits<double>::quiet_NaN()});
  EXPECT_EQ(bytes_of(f), (std::array<std::uint8_t, 8>{0x7F, 0xFF, 0x80, 0x00, 0x00, 0x00}));
}

}  // namespace
}  // namespace lrodom::sim
