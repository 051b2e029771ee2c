#pragma once
// Turns one parsed data packet into 3D returns: per-laser azimuth interpolated between blocks,
// each return's firing time, the model's geometry. Pure: no state kept between packets.

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/common/lidar_model.hpp"
#include "core/common/lidar_point.hpp"
#include "drivers/velodyne/velodyne_model.hpp"
#include "drivers/velodyne/velodyne_packet.hpp"

namespace lrodom::drivers::velodyne {

struct DecodedReturn {
  float x;  // sensor frame: x forward, y left, z up (m)
  float y;
  float z;
  std::uint32_t time_offset_ns;       // firing time after the packet's timestamp
  std::uint16_t azimuth_cdeg;         // azimuth of this laser's beam (0.01 deg, clockwise)
  std::uint16_t firing_azimuth_cdeg;  // azimuth of the head when it fired, before beam offsets
  std::uint8_t reflectivity;
  std::uint8_t ring;
  core::EchoKind echo;
};

inline constexpr std::size_t kMaxReturnsPerPacket = kBlocksPerPacket * kRecordsPerBlock;

struct DecodedPacket {
  std::array<DecodedReturn, kMaxReturnsPerPacket> returns;
  std::size_t count = 0;              // valid returns, in firing-time order
  std::uint32_t invalid_returns = 0;  // records with distance 0
};

// The return mode a factory byte announces, or kUnknown.
core::ReturnMode return_mode_from_byte(std::uint8_t byte) noexcept;

// Decodes `packet` as `spec` in `mode` (kStrongest, kLast or kDual; kUnknown decodes nothing).
// Dual mode: blocks come in pairs of equal azimuth, last echo first; a pair whose echoes are
// identical gives one return marked kStrongestAndLast.
void decode_returns(const DataPacket& packet, const ModelSpec& spec, core::ReturnMode mode,
                    DecodedPacket& out) noexcept;

// Time covered by one packet's firings (the nominal packet period): 12 blocks in single-return
// mode, 6 block pairs in dual mode.
double packet_duration_us(const ModelSpec& spec, core::ReturnMode mode) noexcept;

}  // namespace lrodom::drivers::velodyne
