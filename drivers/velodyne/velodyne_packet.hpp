#pragma once
// Velodyne wire format: the raw layout of data and position packets, parsed without
// interpretation (no model, no geometry). Pure functions over bytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace lrodom::drivers::velodyne {

inline constexpr std::size_t kDataPacketSize = 1206;
inline constexpr std::size_t kPositionPacketSize = 512;
inline constexpr std::uint16_t kDefaultDataPort = 2368;
inline constexpr std::uint16_t kDefaultPositionPort = 8308;
inline constexpr std::size_t kBlocksPerPacket = 12;
inline constexpr std::size_t kRecordsPerBlock = 32;
inline constexpr std::uint16_t kBlockFlag = 0xEEFF;  // bytes FF EE read little-endian

// Factory byte 0 (return mode) and byte 1 (product id).
inline constexpr std::uint8_t kReturnStrongest = 0x37;
inline constexpr std::uint8_t kReturnLast = 0x38;
inline constexpr std::uint8_t kReturnDual = 0x39;
inline constexpr std::uint8_t kProductHdl32e = 0x21;
inline constexpr std::uint8_t kProductVlp16 = 0x22;
inline constexpr std::uint8_t kProductPuckHiRes = 0x24;
inline constexpr std::uint8_t kProductVlp32c = 0x28;

enum class PacketStatus : std::uint8_t {
  kOk,
  kWrongLength,        // not 1206 (data) / 512 (position) bytes
  kBadBlockFlag,       // a block does not start with FF EE
  kBadAzimuth,         // a block azimuth >= 36000
  kUnknownProduct,     // product id not supported and no model override
  kUnknownReturnMode,  // return-mode byte not 0x37/0x38/0x39
};

std::string_view to_string(PacketStatus s);

struct RawBlock {
  std::uint16_t azimuth_cdeg;                              // 0.01 deg, 0..35999
  std::array<std::uint16_t, kRecordsPerBlock> distance;    // device units (2 mm or 4 mm), 0 = none
  std::array<std::uint8_t, kRecordsPerBlock> reflectivity;
};

struct DataPacket {
  std::array<RawBlock, kBlocksPerPacket> blocks;
  std::uint32_t timestamp_us;  // microseconds past the top of the hour, sensor clock
  std::uint8_t return_mode;    // factory byte 0
  std::uint8_t product_id;     // factory byte 1
};

// Parses the 1206-byte payload. Does not look at the factory bytes beyond copying them.
PacketStatus parse_data_packet(std::span<const std::uint8_t> payload, DataPacket& out) noexcept;

enum class PpsStatus : std::uint8_t { kAbsent = 0, kSynchronizing = 1, kLocked = 2, kError = 3 };

struct PositionPacket {
  std::uint32_t timestamp_us;  // microseconds past the hour, sensor clock
  std::uint8_t pps_status_raw;
  std::array<char, 128> nmea;  // NUL-terminated copy of the sentence (CR/LF stripped)
  std::size_t nmea_length;

  PpsStatus pps() const noexcept {
    return pps_status_raw <= 3 ? static_cast<PpsStatus>(pps_status_raw) : PpsStatus::kError;
  }
  std::string_view nmea_sentence() const noexcept { return {nmea.data(), nmea_length}; }
};

// Parses the 512-byte payload sent to port 8308: timestamp at byte 198, PPS status at 202,
// NMEA sentence from 206.
PacketStatus parse_position_packet(std::span<const std::uint8_t> payload,
                                   PositionPacket& out) noexcept;

}  // namespace lrodom::drivers::velodyne
