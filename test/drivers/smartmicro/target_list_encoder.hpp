#pragma once
// Builds smartmicro target-list CAN frames from physical values, for the cycle-level tests, the
// fuzz seeds and the benchmark only. The bit positions are written out again here from the
// protocol description instead of being shared with the decoder, so a layout slip in one cannot
// hide in the other. Decoding truth comes from the golden vectors and hand-computed cases in
// test_target_list_decoder.cpp, never from a round trip through this file alone.

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"
#include "drivers/smartmicro/target_list_decoder.hpp"

namespace lrodom::test::smartmicro {

using Payload = std::array<std::uint8_t, 8>;
using drivers::smartmicro::TargetLayout;

// Writes `raw` into bits [lsb, lsb + width) of `word`; a value that does not fit is a test bug.
inline void put_bits(std::uint64_t& word, unsigned lsb, unsigned width, std::int64_t raw) {
  if (raw < 0 || raw >= (std::int64_t{1} << width)) throw std::out_of_range("field value");
  word |= static_cast<std::uint64_t>(raw) << lsb;
}

// The raw value whose (raw - offset) * scale is nearest to `value`.
inline std::int64_t to_raw(double value, double offset, double scale) {
  return std::llround(value / scale + offset);
}

inline Payload to_payload(std::uint64_t word) {
  Payload p{};
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = static_cast<std::uint8_t>(word >> (8 * i));
  return p;
}

struct CycleInfo {
  double cycle_duration_s = 0.055;
  std::uint32_t cycle_count = 0;
  std::uint8_t target_count = 0;
  std::uint8_t tx_antenna = 0;
  std::uint8_t frequency_sweep = 0;
  std::uint8_t center_frequency = 0;
};

inline Payload header_mux0(const CycleInfo& info) {
  std::uint64_t w = 0;
  put_bits(w, 0, 12, to_raw(info.cycle_duration_s * 1e3, 0, 0.064));
  put_bits(w, 15, 32, info.cycle_count);
  put_bits(w, 47, 8, info.target_count);
  put_bits(w, 56, 2, info.tx_antenna);
  put_bits(w, 58, 2, info.frequency_sweep);
  put_bits(w, 60, 2, info.center_frequency);
  return to_payload(w);
}

// Mux 1 or 2 (or the undefined 3) with arbitrary content in the 62 bits below the mux.
inline Payload header_mux(std::uint8_t mux, std::uint64_t content = 0) {
  std::uint64_t w = content & ((std::uint64_t{1} << 62) - 1);
  put_bits(w, 62, 2, mux);
  return to_payload(w);
}

struct Target {
  double range_m = 10.0;
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  double radial_speed_mps = 0.0;
  double rcs_dbsm = 0.0;
  double power_db = 60.0;
  double noise_db = 20.0;
};

inline Payload target_part_a(const Target& t, TargetLayout layout = TargetLayout::kV5) {
  std::uint64_t w = 0;
  put_bits(w, 1, 13, to_raw(t.range_m, 0, 0.04));
  put_bits(w, 22, 10, to_raw(t.azimuth_deg, 511, 0.16));
  if (layout == TargetLayout::kV5) {
    put_bits(w, 39, 12, to_raw(t.radial_speed_mps, 2992, 0.04));
  } else {
    put_bits(w, 39, 13, to_raw(t.radial_speed_mps, 4096, 0.04));
  }
  return to_payload(w);
}

inline Payload target_part_b(const Target& t) {
  std::uint64_t w = 1;  // bit 0 marks part B
  put_bits(w, 1, 8, to_raw(t.rcs_dbsm, 75, 0.2));
  put_bits(w, 9, 8, to_raw(t.power_db, 0, 1.0));
  put_bits(w, 17, 8, to_raw(t.noise_db, 0, 0.5));
  put_bits(w, 37, 10, to_raw(t.elevation_deg, 511, 0.04));
  return to_payload(w);
}

inline drivers::can::CanFrame classic_frame(std::uint32_t id, const Payload& payload,
                                            core::TimeNs time_ns) {
  drivers::can::CanFrame f;
  f.time_ns = time_ns;
  f.id = id;
  f.len = 8;
  for (std::size_t i = 0; i < payload.size(); ++i) f.data[i] = payload[i];
  return f;
}

// One whole cycle in bus order: mux 0, 1, 2, then part A and B of each target; frame n is
// received at start_ns + n * step_ns. The header's target count is targets.size().
inline std::vector<drivers::can::CanFrame> cycle_frames(std::uint32_t base_id, CycleInfo info,
                                                        const std::vector<Target>& targets,
                                                        core::TimeNs start_ns,
                                                        core::TimeNs step_ns = 100 * core::kNsPerUs,
                                                        TargetLayout layout = TargetLayout::kV5) {
  info.target_count = static_cast<std::uint8_t>(targets.size());
  std::vector<drivers::can::CanFrame> frames;
  auto push = [&](std::uint32_t id, const Payload& p) {
    frames.push_back(
        classic_frame(id, p, start_ns + static_cast<core::TimeNs>(frames.size()) * step_ns));
  };
  push(base_id, header_mux0(info));
  push(base_id, header_mux(1));
  push(base_id, header_mux(2));
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const auto id = base_id + 1 + static_cast<std::uint32_t>(i);
    push(id, target_part_a(targets[i], layout));
    push(id, target_part_b(targets[i]));
  }
  return frames;
}

}  // namespace lrodom::test::smartmicro
