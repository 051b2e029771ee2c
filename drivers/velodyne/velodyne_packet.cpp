#include "drivers/velodyne/velodyne_packet.hpp"

#include <algorithm>

#include "core/common/byte_order.hpp"

namespace lrodom::drivers::velodyne {
namespace {

// Velodyne packets are little-endian throughout.
using core::load_le16;
using core::load_le32;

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
  for (std::size_t b = 0; b < kBlocksPerPacket; ++b) {
    const std::size_t block = b * kBlockSize;
    if (load_le16(payload, block) != kBlockFlag) return PacketStatus::kBadBlockFlag;
    RawBlock& raw = out.blocks[b];
    raw.azimuth_cdeg = load_le16(payload, block + 2);
    if (raw.azimuth_cdeg >= 36000) return PacketStatus::kBadAzimuth;
    for (std::size_t k = 0, record = block + 4; k < kRecordsPerBlock; ++k, record += 3) {
      raw.distance[k] = load_le16(payload, record);
      raw.reflectivity[k] = payload[record + 2];
    }
  }
  out.timestamp_us = load_le32(payload, kTimestampOffset);
  out.return_mode = payload[kTimestampOffset + 4];
  out.product_id = payload[kTimestampOffset + 5];
  return PacketStatus::kOk;
}

PacketStatus parse_position_packet(std::span<const std::uint8_t> payload,
                                   PositionPacket& out) noexcept {
  if (payload.size() != kPositionPacketSize) return PacketStatus::kWrongLength;
  out.timestamp_us = load_le32(payload, kPositionTimestampOffset);
  out.pps_status_raw = payload[kPositionPpsOffset];
  // The sentence is NUL-padded; older firmware also appends CR LF. Keep the printable part.
  const std::size_t max_len = std::min(out.nmea.size() - 1, kPositionPacketSize - kPositionNmeaOffset);
  std::size_t n = 0;
  while (n < max_len) {
    const auto c = static_cast<char>(payload[kPositionNmeaOffset + n]);
    if (c == '\0' || c == '\r' || c == '\n') break;
    out.nmea[n++] = c;
  }
  out.nmea[n] = '\0';
  out.nmea_length = n;
  return PacketStatus::kOk;
}

}  // namespace lrodom::drivers::velodyne
