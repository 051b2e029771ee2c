#pragma once
// Pure decoders for the classic-CAN frames of a smartmicro UMRR / DRVEGRD target list: 8 bytes
// in, physical values (SI, dB) out. No state and no I/O; RadarCycleAssembler joins the frames of
// one measurement cycle. The signals are laid out on the frame read as a little-endian 64-bit
// word, so every field is (word >> lsb) & mask.

#include <cstddef>
#include <cstdint>
#include <span>

namespace lrodom::drivers::smartmicro {

inline constexpr std::size_t kFrameBytes = 8;
using FrameBytes = std::span<const std::uint8_t, kFrameBytes>;

// The target-list versions differ only in the radial speed field of part A.
enum class TargetLayout : std::uint8_t {
  kV5,  // 12 bits at 39, offset 2992
  kV8,  // 13 bits at 39, offset 4096
};

// One of the three header frames on the base id, told apart by their mux (bits 62..63).
struct HeaderFrame {
  std::uint8_t mux = 0;    // 0, 1 or 2; 3 is not defined by the protocol
  std::uint64_t word = 0;  // the whole frame; mux 1 and 2 are kept raw, undecoded
  // Decoded from mux 0 only, zero for the others:
  float cycle_duration_s = 0;
  std::uint32_t cycle_count = 0;
  std::uint8_t target_count = 0;  // targets announced for this cycle
  std::uint8_t tx_antenna = 0;
  std::uint8_t frequency_sweep = 0;
  std::uint8_t center_frequency = 0;
};

// Each target is sent as two frames on the same id, told apart by bit 0.
enum class TargetPart : std::uint8_t { kA, kB };

struct TargetPartA {
  float range_m = 0;
  float azimuth_rad = 0;       // as the sensor reports it: positive to the left
  float radial_speed_mps = 0;  // negative when the target approaches
};

struct TargetPartB {
  float rcs_dbsm = 0;
  float power_db = 0;
  float noise_db = 0;
  float elevation_rad = 0;  // positive up
};

constexpr std::uint64_t frame_word(FrameBytes bytes) noexcept {
  std::uint64_t word = 0;
  for (std::size_t i = 0; i < kFrameBytes; ++i) word |= std::uint64_t{bytes[i]} << (8 * i);
  return word;
}

// Bits [lsb, lsb + width) of `word`; width below 64.
constexpr std::uint64_t bit_field(std::uint64_t word, unsigned lsb, unsigned width) noexcept {
  return (word >> lsb) & ((std::uint64_t{1} << width) - 1);
}

HeaderFrame decode_header(FrameBytes bytes) noexcept;

constexpr TargetPart target_part(FrameBytes bytes) noexcept {
  return (bytes[0] & 0x01) == 0 ? TargetPart::kA : TargetPart::kB;
}

// These decode the fields whatever bit 0 says; callers check target_part() first.
TargetPartA decode_target_part_a(FrameBytes bytes, TargetLayout layout) noexcept;
TargetPartB decode_target_part_b(FrameBytes bytes) noexcept;

}  // namespace lrodom::drivers::smartmicro
