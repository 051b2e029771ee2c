#include "tools/sim/wire/vlp16_encoder.hpp"

#include <cmath>

#include "tools/sim/wire/byte_store.hpp"
#include "tools/sim/wire/quantize.hpp"

namespace lrodom::sim {
namespace {

constexpr std::size_t kBlockSize = 100;
constexpr std::size_t kRecordSize = 3;
constexpr std::size_t kTimestampOffset = kVlp16Blocks * kBlockSize;
constexpr std::uint8_t kReturnStrongest = 0x37;
constexpr std::uint8_t kProductVlp16 = 0x22;
constexpr std::int64_t kAzimuthCounts = 36000;
constexpr std::int64_t kMaxDistanceCounts = 0xFFFF;

constexpr std::size_t kPositionTimestampOffset = 198;
constexpr std::size_t kPositionPpsOffset = 202;
constexpr std::size_t kPositionNmeaOffset = 206;

std::uint16_t azimuth_counts(double azimuth_deg) noexcept {
  if (!std::isfinite(azimuth_deg)) return 0;  // no direction to wrap; 0 keeps the block valid
  const double wrapped = std::fmod(azimuth_deg, 360.0);
  const auto counts =
      static_cast<std::int64_t>(std::round((wrapped < 0 ? wrapped + 360.0 : wrapped) * 100.0));
  // 359.996 deg rounds to 36000, which is 0.
  return static_cast<std::uint16_t>(counts % kAzimuthCounts);
}

std::uint16_t distance_counts(double distance_m) noexcept {
  const std::int64_t counts =
      quantize(distance_m, kVlp16DistanceStepM, 0, 0, kMaxDistanceCounts + 1);
  return counts > kMaxDistanceCounts ? 0 : static_cast<std::uint16_t>(counts);
}

}  // namespace

void encode_vlp16_data_packet(std::span<const Vlp16Block, kVlp16Blocks> blocks,
                              std::uint32_t timestamp_us, Vlp16DataPacket& out) noexcept {
  for (std::size_t b = 0; b < kVlp16Blocks; ++b) {
    const std::size_t block = b * kBlockSize;
    out[block] = 0xFF;
    out[block + 1] = 0xEE;
    store_le16(out, block + 2, azimuth_counts(blocks[b].azimuth_deg));
    for (std::size_t k = 0; k < kVlp16RecordsPerBlock; ++k) {
      const std::size_t record = block + 4 + k * kRecordSize;
      store_le16(out, record, distance_counts(blocks[b].records[k].distance_m));
      out[record + 2] = blocks[b].records[k].reflectivity;
    }
  }
  store_le32(out, kTimestampOffset, timestamp_us);
  out[kTimestampOffset + 4] = kReturnStrongest;
  out[kTimestampOffset + 5] = kProductVlp16;
}

bool encode_vlp16_position_packet(std::uint32_t timestamp_us, std::uint8_t pps_status,
                                  std::string_view nmea, Vlp16PositionPacket& out) noexcept {
  if (nmea.size() > kVlp16MaxNmea) return false;
  out.fill(0);
  store_le32(out, kPositionTimestampOffset, timestamp_us);
  out[kPositionPpsOffset] = pps_status;
  for (std::size_t i = 0; i < nmea.size(); ++i) {
    out[kPositionNmeaOffset + i] = static_cast<std::uint8_t>(nmea[i]);
  }
  return true;
}

}  // namespace lrodom::sim
