#pragma once
// Builds VLP-16 UDP payloads as the sensor sends them, from the VLP-16 user manual's layout
// (written out here again rather than shared with drivers/velodyne, so that an error in one shows
// up against the other in the tests).
//
// Data packet, 1206 bytes, little-endian: 12 blocks of 100 bytes, each FF EE, azimuth (u16, 0.01
// deg, 0..35999), then 32 records of distance (u16, 2 mm) and reflectivity (u8); then the
// timestamp (u32, microseconds past the hour) and the factory bytes 0x37 (strongest return) and
// 0x22 (VLP-16). A block holds two firing sequences of the 16 lasers: record k is laser k % 16
// of sequence k / 16, and the block azimuth is that of its first firing.
//
// Position packet, 512 bytes: zero except the timestamp (u32 LE) at 198, the PPS status at 202 and
// the NMEA sentence (at most 128 bytes, NUL-padded) from 206.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace lrodom::sim {

inline constexpr std::size_t kVlp16DataPacketSize = 1206;
inline constexpr std::size_t kVlp16PositionPacketSize = 512;
inline constexpr std::size_t kVlp16Blocks = 12;
inline constexpr std::size_t kVlp16RecordsPerBlock = 32;
inline constexpr std::size_t kVlp16MaxNmea = 128;
inline constexpr double kVlp16DistanceStepM = 0.002;

struct Vlp16Record {
  // 0, or a distance that rounds to 0 counts or exceeds the field (131.07 m), is sent as "no
  // return": the sensor reports nothing it did not measure, never a clipped range.
  double distance_m = 0;
  std::uint8_t reflectivity = 0;
};

struct Vlp16Block {
  double azimuth_deg = 0;  // clockwise seen from above, any finite value: wrapped to [0, 360)
  std::array<Vlp16Record, kVlp16RecordsPerBlock> records{};
};

using Vlp16DataPacket = std::array<std::uint8_t, kVlp16DataPacketSize>;
using Vlp16PositionPacket = std::array<std::uint8_t, kVlp16PositionPacketSize>;

// `timestamp_us` is the sensor's time past the top of the hour (0..3'599'999'999).
void encode_vlp16_data_packet(std::span<const Vlp16Block, kVlp16Blocks> blocks,
                              std::uint32_t timestamp_us, Vlp16DataPacket& out) noexcept;

// False, leaving `out` untouched, when `nmea` is longer than kVlp16MaxNmea bytes: a cut
// sentence would lose its checksum, so it is refused rather than truncated.
bool encode_vlp16_position_packet(std::uint32_t timestamp_us, std::uint8_t pps_status,
                                  std::string_view nmea, Vlp16PositionPacket& out) noexcept;

}  // namespace lrodom::sim
