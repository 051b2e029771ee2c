// The frame decoders against the golden vectors (public test vectors of an independent decoder)
// and hand-computed frames. Each expectation below is worked out by hand from the bytes in the
// comment beside it, not from the code under test.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <numbers>

#include "drivers/smartmicro/target_list_decoder.hpp"

namespace lrodom::drivers::smartmicro {
namespace {

using Bytes = std::array<std::uint8_t, 8>;

constexpr double deg(double d) { return d * std::numbers::pi / 180.0; }

// Golden vectors.
constexpr Bytes kHeaderMux0{0x5B, 0x83, 0x82, 0x32, 0x3B, 0x80, 0x88, 0x0C};
constexpr Bytes kHeaderMux1{0x89, 0x83, 0x06, 0x00, 0x00, 0x00, 0x00, 0x40};
constexpr Bytes kHeaderMux2{0x6A, 0x7C, 0x26, 0xA3, 0x00, 0x00, 0x00, 0x80};
constexpr Bytes kTargetPartA{0x62, 0xC1, 0x40, 0x55, 0x03, 0xD8, 0x0D, 0x00};
constexpr Bytes kTargetPartB{0x6D, 0x0A, 0x7D, 0x01, 0x60, 0xCB, 0x01, 0x00};

TEST(SmartmicroDecoder, FrameWordIsLittleEndian) {
  EXPECT_EQ(frame_word(kHeaderMux0), 0x0C88'803B'3282'835BULL);
  EXPECT_EQ(bit_field(0x0C88'803B'3282'835BULL, 0, 12), 0x35BU);
  EXPECT_EQ(bit_field(~0ULL, 15, 32), 0xFFFF'FFFFULL);
}

// 5B 83 82 32 3B 80 88 0C, w = 0x0C88803B3282835B:
//   mux f(62,2): byte 7 = 0x0C, bits 6..7 = 0                       -> mux 0
//   f(0,12) = 0x35B = 859; 859 * 0.064 ms                           -> 54.976 ms
//   f(15,32): bit 15 = bit 7 of 0x83 = 1; bits 16..46 = low 31 bits of the bytes 2..5 word
//             0x803B3282 = 0x003B3282; (0x003B3282 << 1) | 1 = 0x766505 -> 7759109
//   f(47,8): bit 47 = bit 7 of 0x80 = 1; bits 48..54 = 0x88 & 0x7F = 0x08; (0x08 << 1) | 1 -> 17
//   byte 7 = 0x0C = 0b00'00'11'00: tx f(56,2) = 0, sweep f(58,2) = 3, centre f(60,2) = 0
TEST(SmartmicroDecoder, GoldenHeaderMux0) {
  const HeaderFrame h = decode_header(kHeaderMux0);
  EXPECT_EQ(h.mux, 0);
  EXPECT_FLOAT_EQ(h.cycle_duration_s, 54.976e-3F);
  EXPECT_EQ(h.cycle_count, 7759109U);
  EXPECT_EQ(h.target_count, 17);
  EXPECT_EQ(h.tx_antenna, 0);
  EXPECT_EQ(h.frequency_sweep, 3);
  EXPECT_EQ(h.center_frequency, 0);
  EXPECT_EQ(h.word, 0x0C88'803B'3282'835BULL);
}

// Byte 7 = 0x40 -> bits 62..63 = 1; byte 7 = 0x80 -> 2. Their content stays raw.
TEST(SmartmicroDecoder, GoldenHeaderMux1And2AreKeptRaw) {
  const HeaderFrame h1 = decode_header(kHeaderMux1);
  EXPECT_EQ(h1.mux, 1);
  EXPECT_EQ(h1.word, 0x4000'0000'0006'8389ULL);
  EXPECT_EQ(h1.cycle_count, 0U);
  EXPECT_EQ(h1.target_count, 0);
  EXPECT_EQ(h1.cycle_duration_s, 0.0F);
  const HeaderFrame h2 = decode_header(kHeaderMux2);
  EXPECT_EQ(h2.mux, 2);
  EXPECT_EQ(h2.word, 0x8000'0000'A326'7C6AULL);
  EXPECT_EQ(h2.target_count, 0);
}

// All 62 bits below the mux set: each field at its maximum, and the undefined mux 3.
TEST(SmartmicroDecoder, HeaderFieldMaxima) {
  const HeaderFrame h = decode_header(Bytes{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x3F});
  EXPECT_EQ(h.mux, 0);
  EXPECT_FLOAT_EQ(h.cycle_duration_s, 4095 * 0.064e-3F);  // 262.08 ms
  EXPECT_EQ(h.cycle_count, 0xFFFF'FFFFU);
  EXPECT_EQ(h.target_count, 255);
  EXPECT_EQ(h.tx_antenna, 3);
  EXPECT_EQ(h.frequency_sweep, 3);
  EXPECT_EQ(h.center_frequency, 3);
  EXPECT_EQ(decode_header(Bytes{0, 0, 0, 0, 0, 0, 0, 0xC0}).mux, 3);
}

// Bits 12..14 and 55 belong to no field (byte 1 = 0x70 sets 12..14, byte 6 = 0x80 sets 55).
TEST(SmartmicroDecoder, HeaderUnusedBitsAreIgnored) {
  const HeaderFrame h = decode_header(Bytes{0x00, 0x70, 0x00, 0x00, 0x00, 0x00, 0x80, 0x00});
  EXPECT_EQ(h.mux, 0);
  EXPECT_EQ(h.cycle_duration_s, 0.0F);
  EXPECT_EQ(h.cycle_count, 0U);
  EXPECT_EQ(h.target_count, 0);
  EXPECT_EQ(h.tx_antenna, 0);
}

// 62 C1 40 55 03 D8 0D 00, w = 0x000DD8035540C162:
//   f(0,1) = 0x62 & 1 = 0                                             -> part A
//   f(1,13) = (0xC162 >> 1) & 0x1FFF = 0x00B1 = 177; * 0.04            -> 7.08 m
//   f(22,10): bits 16..31 = 0x5540; >> 6 = 0x155 = 341; (341 - 511) * 0.16
//             = -170 * 0.16                                           -> -27.2 deg
//   f(39,12): bits 32..55 = 0x0DD803; >> 7 = 0x1BB0; & 0xFFF = 0xBB0 = 2992;
//             (2992 - 2992) * 0.04                                    -> 0.0 m/s
TEST(SmartmicroDecoder, GoldenTargetPartA) {
  EXPECT_EQ(target_part(kTargetPartA), TargetPart::kA);
  const TargetPartA a = decode_target_part_a(kTargetPartA, TargetLayout::kV5);
  EXPECT_NEAR(a.range_m, 7.08, 1e-6);
  EXPECT_NEAR(a.azimuth_rad, deg(-27.2), 1e-6);
  EXPECT_NEAR(a.radial_speed_mps, 0.0, 1e-6);
}

// The same bytes read as V8: f(39,13) = 0x1BB0 = 7088; (7088 - 4096) * 0.04 = 119.68 m/s. So the
// golden speed of 0.0 holds only for the V5 layout, which is therefore the default.
TEST(SmartmicroDecoder, GoldenTargetPartAReadAsV8) {
  const TargetPartA a = decode_target_part_a(kTargetPartA, TargetLayout::kV8);
  EXPECT_NEAR(a.range_m, 7.08, 1e-6);
  EXPECT_NEAR(a.radial_speed_mps, 119.68, 1e-4);
}

// 6D 0A 7D 01 60 CB 01 00, w = 0x0001CB60017D0A6D:
//   f(0,1) = 0x6D & 1 = 1                                       -> part B
//   f(1,8) = (0x0A6D >> 1) & 0xFF = 0x36 = 54; (54 - 75) * 0.2  -> -4.2 dBsm
//   f(9,8) = (0x7D0A6D >> 9) & 0xFF = 0x3E85 & 0xFF = 0x85      -> 133 dB
//   f(17,8): bits 16..31 = 0x017D; >> 1 = 0xBE = 190; * 0.5     -> 95.0 dB
//   f(37,10): bits 32..47 = 0xCB60; >> 5 = 0x65B; & 0x3FF = 0x25B = 603; (603 - 511) * 0.04
//             = 92 * 0.04                                       -> 3.68 deg
TEST(SmartmicroDecoder, GoldenTargetPartB) {
  EXPECT_EQ(target_part(kTargetPartB), TargetPart::kB);
  const TargetPartB b = decode_target_part_b(kTargetPartB);
  EXPECT_NEAR(b.rcs_dbsm, -4.2, 1e-6);
  EXPECT_EQ(b.power_db, 133.0F);
  EXPECT_EQ(b.noise_db, 95.0F);
  EXPECT_NEAR(b.elevation_rad, deg(3.68), 1e-6);
}

// Speed raw 3846 = 0xF06 at bit 39: bit 39 (bit 7 of byte 4) = 0, 0xF06 >> 1 = 0x783 fills
// byte 5 = 0x83 and byte 6 = 0x07.
//   V8: f(39,13) = 3846; (3846 - 4096) * 0.04 = -250 * 0.04 -> -10.0 m/s
//   V5: f(39,12) = 3846; (3846 - 2992) * 0.04 = 854 * 0.04  -> 34.16 m/s
TEST(SmartmicroDecoder, SpeedLayoutsHandComputed) {
  constexpr Bytes kFrame{0x00, 0x00, 0x00, 0x00, 0x00, 0x83, 0x07, 0x00};
  EXPECT_NEAR(decode_target_part_a(kFrame, TargetLayout::kV8).radial_speed_mps, -10.0, 1e-5);
  EXPECT_NEAR(decode_target_part_a(kFrame, TargetLayout::kV5).radial_speed_mps, 34.16, 1e-5);
}

// Raw 4221 = 0x107D uses bit 51, the V8 layout's 13th bit: bit 39 = 1 (byte 4 = 0x80),
// 0x107D >> 1 = 0x83E gives byte 5 = 0x3E and byte 6 = 0x08.
//   V8: (4221 - 4096) * 0.04                       -> +5.0 m/s (receding)
//   V5 drops bit 51: 4221 & 0xFFF = 125; (125 - 2992) * 0.04 -> -114.68 m/s
TEST(SmartmicroDecoder, SpeedV8UsesBit51AndV5IgnoresIt) {
  constexpr Bytes kFrame{0x00, 0x00, 0x00, 0x00, 0x80, 0x3E, 0x08, 0x00};
  EXPECT_NEAR(decode_target_part_a(kFrame, TargetLayout::kV8).radial_speed_mps, 5.0, 1e-5);
  EXPECT_NEAR(decode_target_part_a(kFrame, TargetLayout::kV5).radial_speed_mps, -114.68, 1e-4);
}

// Every field at raw 0 and at its all-ones maximum.
TEST(SmartmicroDecoder, TargetFieldExtremes) {
  constexpr Bytes kZeros{};
  const TargetPartA a0 = decode_target_part_a(kZeros, TargetLayout::kV5);
  EXPECT_EQ(a0.range_m, 0.0F);
  EXPECT_NEAR(a0.azimuth_rad, deg(-511 * 0.16), 1e-6);   // -81.76 deg
  EXPECT_NEAR(a0.radial_speed_mps, -2992 * 0.04, 1e-4);  // -119.68 m/s
  EXPECT_NEAR(decode_target_part_a(kZeros, TargetLayout::kV8).radial_speed_mps, -163.84, 1e-4);
  const TargetPartB b0 = decode_target_part_b(kZeros);
  EXPECT_NEAR(b0.rcs_dbsm, -15.0, 1e-6);
  EXPECT_EQ(b0.power_db, 0.0F);
  EXPECT_EQ(b0.noise_db, 0.0F);
  EXPECT_NEAR(b0.elevation_rad, deg(-511 * 0.04), 1e-6);  // -20.44 deg

  constexpr Bytes kOnes{0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  const TargetPartA a1 = decode_target_part_a(kOnes, TargetLayout::kV5);
  EXPECT_NEAR(a1.range_m, 8191 * 0.04, 1e-4);                    // 327.64 m
  EXPECT_NEAR(a1.azimuth_rad, deg(512 * 0.16), 1e-6);            // 81.92 deg
  EXPECT_NEAR(a1.radial_speed_mps, (4095 - 2992) * 0.04, 1e-4);  // 44.12 m/s
  EXPECT_NEAR(decode_target_part_a(kOnes, TargetLayout::kV8).radial_speed_mps, 163.8, 1e-4);
  const TargetPartB b1 = decode_target_part_b(kOnes);
  EXPECT_NEAR(b1.rcs_dbsm, 36.0, 1e-5);  // (255 - 75) * 0.2
  EXPECT_EQ(b1.power_db, 255.0F);
  EXPECT_EQ(b1.noise_db, 127.5F);
  EXPECT_NEAR(b1.elevation_rad, deg(512 * 0.04), 1e-6);  // 20.48 deg
}

}  // namespace
}  // namespace lrodom::drivers::smartmicro
