#pragma once
// Frames of a smartmicro UMRR / DRVEGRD target list (V5 layout), from physical values, as the
// sensor sends them on classic CAN with 8 data bytes. The signals sit in the frame read as a
// little-endian 64-bit word w, field f(lsb, n) = bits lsb .. lsb + n - 1:
//
//   header, id base, mux f(62,2) = 0, 1, 2 in that order each cycle;
//     mux 0: cycle duration f(0,12) x 0.064 ms, cycle count f(15,32), targets f(47,8),
//            tx antenna f(56,2), frequency sweep f(58,2), centre frequency f(60,2)
//     mux 1, 2: content not modelled, sent as given
//   target i (0-based), id base + 1 + i, two frames:
//     part A, f(0,1) = 0: range f(1,13) x 0.04 m, azimuth (f(22,10) - 511) x 0.16 deg,
//            radial speed (f(39,12) - 2992) x 0.04 m/s
//     part B, f(0,1) = 1: RCS (f(1,8) - 75) x 0.2 dBsm, power f(9,8) dB, noise f(17,8) x 0.5 dB,
//            elevation (f(37,10) - 511) x 0.04 deg
//
// Every value is rounded to its field's step and saturated to its range; bits outside the fields
// are 0. Target frames go on base_id + 1 + index, which the caller keeps an 11-bit id (the sensor
// sends at most 255 targets above a base of at most 0x700). Frames have time_ns 0: the caller
// times them (CanBusClock).

#include <cstdint>

#include "drivers/can/can_frame.hpp"

namespace lrodom::sim {

inline constexpr std::uint32_t kSmartmicroBaseId = 0x400;

struct SmartmicroHeader {
  double cycle_duration_s = 0;
  std::uint32_t cycle_count = 0;
  std::uint8_t target_count = 0;
  std::uint8_t tx_antenna = 0;        // 2 bits; higher bits dropped
  std::uint8_t frequency_sweep = 0;   // 2 bits
  std::uint8_t center_frequency = 0;  // 2 bits
};

struct SmartmicroTarget {
  double range_m = 0;
  double azimuth_rad = 0;       // positive to the left
  double radial_speed_mps = 0;  // negative when approaching
  double rcs_dbsm = 0;
  double power_db = 0;
  double noise_db = 0;
  double elevation_rad = 0;  // positive up
};

drivers::can::CanFrame encode_smartmicro_header(const SmartmicroHeader& header,
                                                std::uint32_t base_id = kSmartmicroBaseId) noexcept;

// Mux 1 or 2 (`mux` & 3 is what is sent): `word` with its top two bits replaced by the mux.
drivers::can::CanFrame encode_smartmicro_raw_header(
    std::uint8_t mux, std::uint64_t word, std::uint32_t base_id = kSmartmicroBaseId) noexcept;

drivers::can::CanFrame encode_smartmicro_target_a(
    std::uint8_t index, const SmartmicroTarget& target,
    std::uint32_t base_id = kSmartmicroBaseId) noexcept;
drivers::can::CanFrame encode_smartmicro_target_b(
    std::uint8_t index, const SmartmicroTarget& target,
    std::uint32_t base_id = kSmartmicroBaseId) noexcept;

}  // namespace lrodom::sim
