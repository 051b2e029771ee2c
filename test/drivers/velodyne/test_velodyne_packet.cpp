// Wire-layout parsing, checked on a genuine VLP-16 packet (test/data/README.md) and hand-built
// bytes.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include "drivers/velodyne/velodyne_packet.hpp"

namespace lrodom::drivers::velodyne {
namespace {

std::vector<std::uint8_t> read_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(VelodynePacket, GenuineVlp16PacketParsesToKnownValues) {
  const auto bytes = read_file("test/data/vlp16_single_packet.bin");
  ASSERT_EQ(bytes.size(), kDataPacketSize);
  DataPacket p{};
  ASSERT_EQ(parse_data_packet(bytes, p), PacketStatus::kOk);

  // Known values from the fixture's provenance note.
  const std::array<std::uint16_t, 12> azimuths = {35695, 35733, 35773, 35813, 35853, 35891,
                                                  35931, 35971, 11,    49,    90,    129};
  for (std::size_t b = 0; b < 12; ++b) EXPECT_EQ(p.blocks[b].azimuth_cdeg, azimuths[b]) << b;
  EXPECT_EQ(p.timestamp_us, 1281277058u);
  EXPECT_EQ(p.return_mode, kReturnStrongest);
  EXPECT_EQ(p.product_id, kProductVlp16);
  // Distances in 2 mm units: 0.786 m = 393, 1.398 m = 699, 2.332 m = 1166, 2.324 m = 1162.
  EXPECT_EQ(p.blocks[0].distance[0], 393);
  EXPECT_EQ(p.blocks[0].reflectivity[0], 66);
  EXPECT_EQ(p.blocks[0].distance[1], 699);
  EXPECT_EQ(p.blocks[0].reflectivity[1], 40);
  EXPECT_EQ(p.blocks[0].distance[15], 1166);
  EXPECT_EQ(p.blocks[0].reflectivity[15], 97);
  EXPECT_EQ(p.blocks[0].distance[16], 393);
  EXPECT_EQ(p.blocks[0].distance[31], 1162);
  EXPECT_EQ(p.blocks[0].reflectivity[31], 97);
}

TEST(VelodynePacket, WrongLengthIsRejected) {
  DataPacket p{};
  for (std::size_t n : {0u, 1u, 1205u, 1207u, 1248u}) {
    std::vector<std::uint8_t> bytes(n, 0);
    EXPECT_EQ(parse_data_packet(bytes, p), PacketStatus::kWrongLength) << n;
  }
}

TEST(VelodynePacket, BadBlockFlagIsRejected) {
  auto bytes = read_file("test/data/vlp16_single_packet.bin");
  ASSERT_EQ(bytes.size(), kDataPacketSize);
  bytes[5 * 100 + 1] = 0xDD;  // block 5 flag FF DD: an upper/lower bank flag of other sensors
  DataPacket p{};
  EXPECT_EQ(parse_data_packet(bytes, p), PacketStatus::kBadBlockFlag);
}

TEST(VelodynePacket, AzimuthPastFullTurnIsRejected) {
  auto bytes = read_file("test/data/vlp16_single_packet.bin");
  ASSERT_EQ(bytes.size(), kDataPacketSize);
  bytes[3 * 100 + 2] = 0xA0;  // 36000 = 0x8CA0
  bytes[3 * 100 + 3] = 0x8C;
  DataPacket p{};
  EXPECT_EQ(parse_data_packet(bytes, p), PacketStatus::kBadAzimuth);
}

std::vector<std::uint8_t> position_packet(std::uint32_t ts, std::uint8_t pps, const char* nmea) {
  std::vector<std::uint8_t> bytes(kPositionPacketSize, 0);
  for (int i = 0; i < 4; ++i) bytes[198 + i] = static_cast<std::uint8_t>(ts >> (8 * i));
  bytes[202] = pps;
  std::memcpy(bytes.data() + 206, nmea, std::strlen(nmea));
  return bytes;
}

TEST(VelodynePacket, PositionPacketGivesTimestampPpsAndSentence) {
  const char* nmea =
      "$GPRMC,171423,A,4043.2471,N,07400.4711,W,000.0,000.0,030915,013.0,W*6F\r\n";
  const auto bytes = position_packet(1423123456u, 2, nmea);
  PositionPacket p{};
  ASSERT_EQ(parse_position_packet(bytes, p), PacketStatus::kOk);
  EXPECT_EQ(p.timestamp_us, 1423123456u);
  EXPECT_EQ(p.pps(), PpsStatus::kLocked);
  EXPECT_EQ(p.nmea_sentence(),
            "$GPRMC,171423,A,4043.2471,N,07400.4711,W,000.0,000.0,030915,013.0,W*6F");
}

TEST(VelodynePacket, PositionPacketWithoutSentenceOrWithBadPps) {
  const auto bytes = position_packet(7, 9, "");
  PositionPacket p{};
  ASSERT_EQ(parse_position_packet(bytes, p), PacketStatus::kOk);
  EXPECT_EQ(p.nmea_length, 0u);
  EXPECT_EQ(p.pps(), PpsStatus::kError);
  std::vector<std::uint8_t> short_bytes(511, 0);
  EXPECT_EQ(parse_position_packet(short_bytes, p), PacketStatus::kWrongLength);
}

TEST(VelodynePacket, UnterminatedSentenceIsBounded) {
  std::vector<std::uint8_t> bytes(kPositionPacketSize, 'A');
  PositionPacket p{};
  ASSERT_EQ(parse_position_packet(bytes, p), PacketStatus::kOk);
  EXPECT_EQ(p.nmea_length, p.nmea.size() - 1);
  EXPECT_EQ(p.nmea[p.nmea_length], '\0');
}

}  // namespace
}  // namespace lrodom::drivers::velodyne
