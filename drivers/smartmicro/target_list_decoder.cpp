#include "drivers/smartmicro/target_list_decoder.hpp"

#include <numbers>

namespace lrodom::drivers::smartmicro {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Raw fields are scaled in double and rounded once to float, so a value such as 7.08 m lands on
// the float nearest to it rather than collecting float rounding from the offset and the scale.
float scaled(std::uint64_t raw, double offset, double scale) noexcept {
  return static_cast<float>((static_cast<double>(raw) - offset) * scale);
}

}  // namespace

HeaderFrame decode_header(FrameBytes bytes) noexcept {
  HeaderFrame header;
  header.word = frame_word(bytes);
  header.mux = static_cast<std::uint8_t>(bit_field(header.word, 62, 2));
  if (header.mux != 0) return header;
  header.cycle_duration_s = scaled(bit_field(header.word, 0, 12), 0.0, 0.064e-3);
  header.cycle_count = static_cast<std::uint32_t>(bit_field(header.word, 15, 32));
  header.target_count = static_cast<std::uint8_t>(bit_field(header.word, 47, 8));
  header.tx_antenna = static_cast<std::uint8_t>(bit_field(header.word, 56, 2));
  header.frequency_sweep = static_cast<std::uint8_t>(bit_field(header.word, 58, 2));
  header.center_frequency = static_cast<std::uint8_t>(bit_field(header.word, 60, 2));
  return header;
}

TargetPartA decode_target_part_a(FrameBytes bytes, TargetLayout layout) noexcept {
  const std::uint64_t word = frame_word(bytes);
  TargetPartA a;
  a.range_m = scaled(bit_field(word, 1, 13), 0.0, 0.04);
  a.azimuth_rad = scaled(bit_field(word, 22, 10), 511.0, 0.16 * kRadPerDeg);
  a.radial_speed_mps = layout == TargetLayout::kV5 ? scaled(bit_field(word, 39, 12), 2992.0, 0.04)
                                                   : scaled(bit_field(word, 39, 13), 4096.0, 0.04);
  return a;
}

TargetPartB decode_target_part_b(FrameBytes bytes) noexcept {
  const std::uint64_t word = frame_word(bytes);
  TargetPartB b;
  b.rcs_dbsm = scaled(bit_field(word, 1, 8), 75.0, 0.2);
  b.power_db = scaled(bit_field(word, 9, 8), 0.0, 1.0);
  b.noise_db = scaled(bit_field(word, 17, 8), 0.0, 0.5);
  b.elevation_rad = scaled(bit_field(word, 37, 10), 511.0, 0.04 * kRadPerDeg);
  return b;
}

}  // namespace lrodom::drivers::smartmicro
