#include "tools/sim/wire/can_bus_clock.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>

namespace lrodom::sim {
namespace {

namespace can = drivers::can;

// Extended frame with 8 data bytes: 1 + 11 + 1 + 1 + 18 + 1 + 1 + 1 + 4 + 64 bits before the CRC.
constexpr std::size_t kMaxCrcBits = 103;
constexpr unsigned kCrcBits = 15;
constexpr std::uint16_t kCrcPolynomial = 0x4599;
constexpr unsigned kStuffRun = 5;

// The unstuffed bits from SOF through the data, most significant first in every field.
struct FrameBits {
  std::array<std::uint8_t, kMaxCrcBits> bits{};
  std::size_t count = 0;

  void push(std::uint32_t value, unsigned width) noexcept {
    for (unsigned i = width; i-- > 0;) bits[count++] = static_cast<std::uint8_t>((value >> i) & 1);
  }
};

FrameBits frame_bits_before_crc(const can::CanFrame& frame) noexcept {
  FrameBits out;
  const std::uint32_t rtr = frame.remote() ? 1 : 0;
  out.push(0, 1);  // SOF, dominant
  if (frame.extended()) {
    out.push(frame.id >> 18, 11);
    out.push(1, 1);  // SRR, recessive
    out.push(1, 1);  // IDE: extended
    out.push(frame.id & 0x3FFFF, 18);
    out.push(rtr, 1);
    out.push(0, 2);  // r1, r0
  } else {
    out.push(frame.id, 11);
    out.push(rtr, 1);
    out.push(0, 2);  // IDE: standard; r0
  }
  out.push(frame.raw_dlc != 0 ? frame.raw_dlc : frame.len, 4);
  if (!frame.remote()) {
    for (std::size_t i = 0; i < frame.len; ++i) out.push(frame.data[i], 8);
  }
  return out;
}

std::uint16_t crc15(const FrameBits& frame) noexcept {
  std::uint16_t crc = 0;
  for (std::size_t i = 0; i < frame.count; ++i) {
    const bool feedback = (((crc >> 14) & 1) ^ frame.bits[i]) != 0;
    crc = static_cast<std::uint16_t>((crc << 1) & 0x7FFF);
    if (feedback) crc ^= kCrcPolynomial;
  }
  return crc;
}

}  // namespace

std::uint16_t can_crc15(const can::CanFrame& frame) noexcept {
  return crc15(frame_bits_before_crc(frame));
}

unsigned can_frame_bits(const can::CanFrame& frame) noexcept {
  FrameBits frame_bits = frame_bits_before_crc(frame);
  const std::uint16_t crc = crc15(frame_bits);
  unsigned stuffed = 0;
  unsigned run = 0;
  std::uint8_t last = 2;  // no bit yet
  const auto send = [&](std::uint8_t bit) {
    run = bit == last ? run + 1 : 1;
    last = bit;
    ++stuffed;
  };
  const auto send_field = [&](std::uint8_t bit) {
    send(bit);
    if (run == kStuffRun) send(static_cast<std::uint8_t>(1 - bit));
  };
  for (std::size_t i = 0; i < frame_bits.count; ++i) send_field(frame_bits.bits[i]);
  for (unsigned i = kCrcBits; i-- > 0;) send_field(static_cast<std::uint8_t>((crc >> i) & 1));
  return stuffed + kCanFrameTailBits + kCanIntermissionBits;
}

std::uint64_t can_arbitration_key(const can::CanFrame& frame) noexcept {
  const std::uint64_t rtr = frame.remote() ? 1 : 0;
  if (!frame.extended()) return (std::uint64_t{frame.id} << 21) | (rtr << 20);
  const std::uint64_t base = frame.id >> 18;
  const std::uint64_t low = frame.id & 0x3FFFF;
  return (base << 21) | (std::uint64_t{1} << 20) | (std::uint64_t{1} << 19) | (low << 1) | rtr;
}

CanBusClock::CanBusClock(std::uint32_t bit_rate_bps) : bit_rate_bps_(bit_rate_bps) {
  if (bit_rate_bps == 0) throw std::invalid_argument("CAN bit rate: 0 is not a bit rate (> 0)");
}

core::TimeNs CanBusClock::bits_duration(unsigned bits) const noexcept {
  const core::TimeNs rate = bit_rate_bps_;
  return (core::TimeNs{bits} * core::kNsPerSec + rate / 2) / rate;
}

core::TimeNs CanBusClock::schedule(core::TimeNs ready, const can::CanFrame& frame) noexcept {
  const core::TimeNs start = std::max(ready, bus_free_);
  const unsigned bits = can_frame_bits(frame);
  bus_free_ = start + bits_duration(bits);
  return start + bits_duration(bits - kCanIntermissionBits);
}

}  // namespace lrodom::sim
