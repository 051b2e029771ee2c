#include "drivers/velodyne/velodyne_packet.hpp"

#include <algorithm>

namespace lrodom::drivers::velodyne {
namespace {

// Velodyne packets are little-endian throughout.
std::uint16_t read_u16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t read_u32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

constexpr std::size_t kBlockSize = 100;  // flag (2) + azimuth (2) + 32 x (distance 2 + reflectivity 1)
constexpr std::size_t kTimestampOffset = kBlocksPerPacket * kBlockSize;  // 1200
constexpr std::size_t kPositionTimestampOffset = 198;
constexpr std::size_t kPositionPpsOffset = 202;
constexpr std::size_t kPositionNmeaOffset = 206;

}  // namespace

std::string_view to_string(PacketStatus s) {
  switch (s) {
    case PacketStatus::kOk: return "ok";
    case PacketStatus::kWrongLength: return "wrong length";
    case PacketStatus::kBadBlockFlag: return "bad block flag";
    case PacketStatus::kBadAzimuth: return "azimuth out of range";
    case PacketStatus::kUnknownProduct: return "unknown product id";
    case PacketStatus::kUnknownReturnMode: return "unknown return mode";
  }
  return "?";
}

PacketStatus parse_data_packet(std::span<const std::uint8_t> payload, DataPacket& out) noexcept {
  if (payload.size() != kDataPacketSize) return PacketStatus::kWrongLength;
  const std::uint8_t* p = payload.data();
  for (std::size_t b = 0; b < kBlocksPerPacket; ++b) {
    const std::uint8_t* block = p + b * kBlockSize;
    if (read_u16(block) != kBlockFlag) return PacketStatus::kBadBlockFlag;
    RawBlock& raw = out.blocks[b];
    raw.azimuth_cdeg = read_u16(block + 2);
    if (raw.azimuth_cdeg >= 36000) return PacketStatus::kBadAzimuth;
    const std::uint8_t* record = block + 4;
    for (std::size_t k = 0; k < kRecordsPerBlock; ++k, record += 3) {
      raw.distance[k] = read_u16(record);
      raw.reflectivity[k] = record[2];
    }
  }
  out.timestamp_us = read_u32(p + kTimestampOffset);
  out.return_mode = p[kTimestampOffset + 4];
  out.product_id = p[kTimestampOffset + 5];
  return PacketStatus::kOk;
}

PacketStatus parse_position_packet(std::span<const std::uint8_t> payload,
                                   PositionPacket& out) noexcept {
  if (payload.size() != kPositionPacketSize) return PacketStatus::kWrongLength;
  const std::uint8_t* p = payload.data();
  out.timestamp_us = read_u32(p + kPositionTimestampOffset);
  out.pps_status_raw = p[kPositionPpsOffset];
  // The sentence is NUL-padded; older firmware also appends CR LF. Keep the printable part.
  const std::size_t max_len = std::min(out.nmea.size() - 1, kPositionPacketSize - kPositionNmeaOffset);
  std::size_t n = 0;
  while (n < max_len) {
    const auto c = static_cast<char>(p[kPositionNmeaOffset + n]);
    if (c == '\0' || c == '\r' || c == '\n') break;
    out.nmea[n++] = c;
  }
  out.nmea[n] = '\0';
  out.nmea_length = n;
  return PacketStatus::kOk;
}

}  // namespace lrodom::drivers::velodyne
