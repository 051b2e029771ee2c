#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <numbers>
#include <vector>

#include "drivers/smartmicro/radar_cycle_assembler.hpp"
#include "drivers/smartmicro/target_list_decoder.hpp"
#include "tools/sim/wire/smartmicro_encoder.hpp"

namespace lrodom::sim {
namespace {

using drivers::can::CanFrame;
namespace sm = drivers::smartmicro;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

std::uint64_t word_of(const CanFrame& f) {
  std::uint64_t w = 0;
  for (std::size_t i = 0; i < 8; ++i) w |= std::uint64_t{f.data[i]} << (8 * i);
  return w;
}

std::uint64_t word_of(const std::array<std::uint8_t, 8>& bytes) {
  std::uint64_t w = 0;
  for (std::size_t i = 0; i < 8; ++i) w |= std::uint64_t{bytes[i]} << (8 * i);
  return w;
}

std::uint64_t mask(std::vector<std::pair<unsigned, unsigned>> fields) {
  std::uint64_t m = 0;
  for (auto [lsb, bits] : fields) m |= ((std::uint64_t{1} << bits) - 1) << lsb;
  return m;
}

// The golden vectors of issue 3 carry bits outside the fields the layout defines (header bit 55,
// part A bits 14..21, 32..38 and 51.., part B bits 47..), which the encoder leaves 0. So the
// encoded frame must equal the golden frame on the defined fields and be 0 elsewhere.
TEST(SmartmicroEncoder, HeaderMux0MatchesTheGoldenVector) {
  const std::array<std::uint8_t, 8> golden{0x5B, 0x83, 0x82, 0x32, 0x3B, 0x80, 0x88, 0x0C};
  SmartmicroHeader h;
  h.cycle_duration_s = 54.976e-3;
  h.cycle_count = 7759109;
  h.target_count = 17;
  h.frequency_sweep = 3;
  const CanFrame f = encode_smartmicro_header(h);
  EXPECT_EQ(f.id, 0x400u);
  EXPECT_EQ(f.len, 8);
  EXPECT_EQ(f.flags, 0);
  const std::uint64_t defined =
      mask({{0, 12}, {15, 32}, {47, 8}, {56, 2}, {58, 2}, {60, 2}, {62, 2}});
  EXPECT_EQ(word_of(f), word_of(golden) & defined);
}

TEST(SmartmicroEncoder, RawHeadersKeepTheirWordAndSetTheMux) {
  const std::array<std::uint8_t, 8> mux1{0x89, 0x83, 0x06, 0x00, 0x00, 0x00, 0x00, 0x40};
  const std::array<std::uint8_t, 8> mux2{0x6A, 0x7C, 0x26, 0xA3, 0x00, 0x00, 0x00, 0x80};
  EXPECT_EQ(word_of(encode_smartmicro_raw_header(1, word_of(mux1) & ~(3ull << 62))), word_of(mux1));
  EXPECT_EQ(word_of(encode_smartmicro_raw_header(2, word_of(mux2))), word_of(mux2));
}

TEST(SmartmicroEncoder, TargetPartsMatchTheGoldenVectors) {
  const std::array<std::uint8_t, 8> golden_a{0x62, 0xC1, 0x40, 0x55, 0x03, 0xD8, 0x0D, 0x00};
  const std::array<std::uint8_t, 8> golden_b{0x6D, 0x0A, 0x7D, 0x01, 0x60, 0xCB, 0x01, 0x00};
  SmartmicroTarget t;
  t.range_m = 7.08;
  t.azimuth_rad = -27.2 * kRadPerDeg;
  t.radial_speed_mps = 0.0;
  t.rcs_dbsm = -4.2;
  t.power_db = 133;
  t.noise_db = 95.0;
  t.elevation_rad = 3.68 * kRadPerDeg;
  const CanFrame a = encode_smartmicro_target_a(4, t);
  const CanFrame b = encode_smartmicro_target_b(4, t);
  EXPECT_EQ(a.id, 0x405u);
  EXPECT_EQ(b.id, 0x405u);
  EXPECT_EQ(word_of(a), word_of(golden_a) & mask({{0, 1}, {1, 13}, {22, 10}, {39, 12}}));
  EXPECT_EQ(word_of(b), word_of(golden_b) & mask({{0, 1}, {1, 8}, {9, 8}, {17, 8}, {37, 10}}));
}

TEST(SmartmicroEncoder, ValuesSaturateToTheirFields) {
  SmartmicroTarget t;
  t.range_m = 1000;      // 13 bits: 8191 x 0.04 = 327.64 m
  t.azimuth_rad = -3.0;  // below (0 - 511) x 0.16 deg
  t.radial_speed_mps = 500;
  t.rcs_dbsm = -100;
  t.power_db = 300;
  t.noise_db = -5;
  t.elevation_rad = 1.0;  // above (1023 - 511) x 0.04 = 20.48 deg
  const std::uint64_t a = word_of(encode_smartmicro_target_a(0, t));
  const std::uint64_t b = word_of(encode_smartmicro_target_b(0, t));
  EXPECT_EQ(sm::bit_field(a, 1, 13), 8191u);
  EXPECT_EQ(sm::bit_field(a, 22, 10), 0u);
  EXPECT_EQ(sm::bit_field(a, 39, 12), 4095u);
  EXPECT_EQ(sm::bit_field(b, 1, 8), 0u);
  EXPECT_EQ(sm::bit_field(b, 9, 8), 255u);
  EXPECT_EQ(sm::bit_field(b, 17, 8), 0u);
  EXPECT_EQ(sm::bit_field(b, 37, 10), 1023u);
}

TEST(SmartmicroEncoder, AssemblerRebuildsTheCycle) {
  const std::vector<SmartmicroTarget> targets{
      {12.3, 10.0 * kRadPerDeg, -1.5, 5.0, 80, 40, 2.0 * kRadPerDeg},
      {45.67, -33.3 * kRadPerDeg, 3.21, -7.3, 100, 55.5, -4.44 * kRadPerDeg}};
  SmartmicroHeader h;
  h.cycle_duration_s = 0.05;
  h.cycle_count = 42;
  h.target_count = static_cast<std::uint8_t>(targets.size());
  std::vector<CanFrame> frames{encode_smartmicro_header(h), encode_smartmicro_raw_header(1, 0),
                               encode_smartmicro_raw_header(2, 0)};
  for (std::size_t i = 0; i < targets.size(); ++i) {
    frames.push_back(encode_smartmicro_target_a(static_cast<std::uint8_t>(i), targets[i]));
    frames.push_back(encode_smartmicro_target_b(static_cast<std::uint8_t>(i), targets[i]));
  }
  sm::RadarCycleAssembler assembler(sm::RadarCycleConfig{});
  sm::FrameResult last;
  for (CanFrame& f : frames) {
    f.time_ns = 1'000;
    last = assembler.add_frame(f);
  }
  ASSERT_EQ(last.outcome, sm::FrameOutcome::kCycleComplete);
  const core::RadarScan& scan = assembler.completed();
  EXPECT_EQ(scan.cycle_count, 42u);
  EXPECT_NEAR(scan.cycle_duration_s, 0.05, 0.032e-3);
  ASSERT_EQ(scan.count, targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const core::RadarPoint& p = scan.points[i];
    const SmartmicroTarget& t = targets[i];
    EXPECT_NEAR(p.range_m, t.range_m, 0.02 + 1e-5);
    EXPECT_NEAR(p.azimuth_rad, t.azimuth_rad, 0.08 * kRadPerDeg + 1e-6);
    EXPECT_NEAR(p.radial_speed_mps, t.radial_speed_mps, 0.02 + 1e-5);
    EXPECT_NEAR(p.rcs_dbsm, t.rcs_dbsm, 0.1 + 1e-5);
    EXPECT_NEAR(p.elevation_rad, t.elevation_rad, 0.02 * kRadPerDeg + 1e-6);
    EXPECT_NEAR(p.snr_db, t.power_db - t.noise_db, 0.25 + 1e-5);
  }
}

}  // namespace
}  // namespace lrodom::sim
