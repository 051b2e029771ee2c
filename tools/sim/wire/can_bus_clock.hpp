#pragma once
// Timing of classic CAN frames on one bus: how many bits a frame occupies, stuff bits included,
// and when each frame leaves the bus when several nodes compete for it.
//
// Frame bits (ISO 11898-1), standard id: SOF, 11 id bits, RTR, IDE, r0, 4 DLC bits, the data, a
// 15-bit CRC; extended id: SOF, 11 base id bits, SRR, IDE, 18 id bits, RTR, r1, r0, DLC, data,
// CRC. From SOF to the end of the CRC the transmitter inserts a bit of opposite value after every
// 5 equal bits (stuff bits count towards the next run). Then come, unstuffed, the CRC delimiter,
// the ACK slot and delimiter, 7 bits of end of frame and the 3-bit intermission before the next
// frame may start. The CRC-15 (polynomial 0x4599) runs over the unstuffed bits from SOF through
// the data. The bit count therefore depends on the frame's content, not only on its length.

#include <cstdint>
#include <span>

#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"

namespace lrodom::sim {

inline constexpr std::uint32_t kDefaultCanBitRate = 1'000'000;
// CRC delimiter, ACK slot, ACK delimiter, end of frame: sent after the stuffed part.
inline constexpr unsigned kCanFrameTailBits = 1 + 2 + 7;
inline constexpr unsigned kCanIntermissionBits = 3;

// The most bits a classic standard-id data frame with `len` data bytes can take, stuff bits and
// intermission included: 8 len + 47 unstuffed, plus at most (34 + 8 len - 1) / 4 stuff bits
// (Davis, Burns, Bril, Lukkien, "Controller Area Network (CAN) schedulability analysis: refuted,
// revisited and revised", Real-Time Systems 35, 2007, eq. 2). For sizing a bus's load.
constexpr unsigned worst_case_frame_bits(unsigned len) noexcept {
  return 8 * len + 47 + (34 + 8 * len - 1) / 4;
}

// The CRC-15 of the frame's unstuffed bits from SOF through the data.
std::uint16_t can_crc15(const drivers::can::CanFrame& frame) noexcept;

// Bits from SOF through the intermission, stuff bits included. The frame must be a classic data
// or remote frame with a valid id for its kind and len <= 8 (raw_dlc, when set, is the DLC sent).
unsigned can_frame_bits(const drivers::can::CanFrame& frame) noexcept;

class CanBusClock {
 public:
  // Throws std::invalid_argument for a bit rate of 0.
  explicit CanBusClock(std::uint32_t bit_rate_bps = kDefaultCanBitRate);

  // Time for `bits` bits on this bus, rounded to the nearest nanosecond.
  core::TimeNs bits_duration(unsigned bits) const noexcept;

  // Sends `frame`, queued at `ready`, as soon as the bus is free: it starts at max(ready, the end
  // of the previous frame's intermission). Returns when its end of frame has passed, the time a
  // receiver (candump) stamps it with; the bus is busy 3 intermission bits longer.
  core::TimeNs schedule(core::TimeNs ready, const drivers::can::CanFrame& frame) noexcept;

  // When the bus is next free.
  core::TimeNs bus_free() const noexcept { return bus_free_; }

 private:
  std::uint32_t bit_rate_bps_;
  core::TimeNs bus_free_ = INT64_MIN;
};

// The arbitration field as the bus compares it, lower wins: the 11 base id bits, then the RTR bit
// of a standard frame or the (recessive) SRR of an extended one, then IDE, then the extended
// frame's 18 low id bits and its RTR. So a standard data frame beats a standard remote frame of
// the same id, which beats an extended frame of the same base id.
std::uint64_t can_arbitration_key(const drivers::can::CanFrame& frame) noexcept;

}  // namespace lrodom::sim
