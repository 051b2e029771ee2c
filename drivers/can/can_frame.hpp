#pragma once
// One CAN or CAN FD frame as lrodom's CAN drivers pass it around: from a candump log or a
// SocketCAN socket to the radar and IMU decoders. A plain value, no allocation.

#include <array>
#include <cstdint>
#include <span>

#include "core/common/time.hpp"

namespace lrodom::drivers::can {

inline constexpr std::size_t kMaxClassicData = 8;
inline constexpr std::size_t kMaxFdData = 64;
inline constexpr std::uint32_t kStandardIdMask = 0x7FF;
inline constexpr std::uint32_t kExtendedIdMask = 0x1FFFFFFF;
// Buses one reader or driver thread serves at most (CanFrame::bus indexes them).
inline constexpr std::size_t kMaxBuses = 8;

// Bits of CanFrame::flags.
enum CanFrameFlag : std::uint8_t {
  kExtendedId = 1u << 0,  // 29-bit identifier
  kRemote = 1u << 1,      // remote transmission request (classic CAN only): no data
  kError = 1u << 2,       // error frame: id holds the error class bits, data the details
  kFd = 1u << 3,          // CAN FD frame
  kBitRateSwitch = 1u << 4,     // CAN FD BRS
  kErrorStateIndicator = 1u << 5,  // CAN FD ESI
};

struct CanFrame {
  core::TimeNs time_ns = 0;  // receive time on the host time base (or the log's time)
  std::uint32_t id = 0;      // 11 or 29 bits without flag bits; error class bits for errors
  std::uint8_t flags = 0;    // CanFrameFlag bits
  std::uint8_t len = 0;      // data bytes: 0..8 classic, 0..64 FD
  // Classic frames may carry a DLC of 9..15 with 8 data bytes (candump's "_<dlc>" suffix);
  // 0 when it equals len.
  std::uint8_t raw_dlc = 0;
  std::uint8_t bus = 0;  // index of the configured bus the frame came from
  std::array<std::uint8_t, kMaxFdData> data{};

  bool extended() const noexcept { return (flags & kExtendedId) != 0; }
  bool remote() const noexcept { return (flags & kRemote) != 0; }
  bool error() const noexcept { return (flags & kError) != 0; }
  bool fd() const noexcept { return (flags & kFd) != 0; }
  std::span<const std::uint8_t> bytes() const noexcept { return {data.data(), len}; }
};

}  // namespace lrodom::drivers::can
