#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

#include "drivers/velodyne/packet_decoder.hpp"
#include "drivers/velodyne/velodyne_model.hpp"
#include "drivers/velodyne/velodyne_packet.hpp"
#include "tools/sim/wire/vlp16_encoder.hpp"

namespace lrodom::sim {
namespace {

namespace velodyne = drivers::velodyne;

// Distinct distances per record, the record's index (modulo 256) as its reflectivity, azimuths 0.2
// deg apart from 350 deg so the packet wraps through 0.
std::array<Vlp16Block, kVlp16Blocks> sample_blocks() {
  std::array<Vlp16Block, kVlp16Blocks> blocks{};
  for (std::size_t b = 0; b < kVlp16Blocks; ++b) {
    blocks[b].azimuth_deg = 359.1 + 0.2 * static_cast<double>(b);
    for (std::size_t k = 0; k < kVlp16RecordsPerBlock; ++k) {
      blocks[b].records[k].distance_m = 1.0 + 0.37 * static_cast<double>(b * 32 + k) / 7.0;
      blocks[b].records[k].reflectivity = static_cast<std::uint8_t>(b * 32 + k);
    }
  }
  return blocks;
}

TEST(Vlp16Encoder, DriverParsesDistancesAzimuthsAndFactoryBytes) {
  const auto blocks = sample_blocks();
  Vlp16DataPacket bytes{};
  encode_vlp16_data_packet(blocks, 1'234'567'890, bytes);
  velodyne::DataPacket p;
  ASSERT_EQ(velodyne::parse_data_packet(bytes, p), velodyne::PacketStatus::kOk);
  EXPECT_EQ(p.timestamp_us, 1'234'567'890u);
  EXPECT_EQ(p.return_mode, velodyne::kReturnStrongest);
  EXPECT_EQ(p.product_id, velodyne::kProductVlp16);
  for (std::size_t b = 0; b < kVlp16Blocks; ++b) {
    // 359.1 deg is 35910, 359.9 is 35990, 360.1 wraps to 10.
    const double expected_cdeg = std::fmod(35910.0 + 20.0 * static_cast<double>(b), 36000.0);
    EXPECT_EQ(p.blocks[b].azimuth_cdeg, static_cast<std::uint16_t>(std::lround(expected_cdeg)));
    for (std::size_t k = 0; k < kVlp16RecordsPerBlock; ++k) {
      const double d = blocks[b].records[k].distance_m;
      EXPECT_LE(std::abs(p.blocks[b].distance[k] * 0.002 - d), 0.001 + 1e-12);
      EXPECT_EQ(p.blocks[b].reflectivity[k], blocks[b].records[k].reflectivity);
    }
  }
}

TEST(Vlp16Encoder, DecodedReturnsHaveTheEncodedRanges) {
  const auto blocks = sample_blocks();
  Vlp16DataPacket bytes{};
  encode_vlp16_data_packet(blocks, 0, bytes);
  velodyne::DataPacket p;
  ASSERT_EQ(velodyne::parse_data_packet(bytes, p), velodyne::PacketStatus::kOk);
  const velodyne::ModelSpec& spec = *velodyne::find_model_spec(core::LidarModel::kVlp16);
  velodyne::DecodedPacket decoded;
  velodyne::decode_returns(p, spec, core::ReturnMode::kStrongest, decoded);
  ASSERT_EQ(decoded.count, kVlp16Blocks * kVlp16RecordsPerBlock);
  for (std::size_t i = 0; i < decoded.count; ++i) {
    const velodyne::DecodedReturn& r = decoded.returns[i];
    // Returns come in firing order, which is record order; the reflectivity (the record's index,
    // modulo 256) confirms it.
    const std::size_t b = i / 32;
    const std::size_t k = i % 32;
    EXPECT_EQ(r.reflectivity, blocks[b].records[k].reflectivity);
    const double range = std::sqrt(double{r.x} * r.x + double{r.y} * r.y + double{r.z} * r.z);
    EXPECT_NEAR(range, blocks[b].records[k].distance_m, 0.001 + 1e-5) << "record " << i;
    EXPECT_EQ(r.ring, spec.ring_of_laser[k % 16]);
  }
}

TEST(Vlp16Encoder, RangesOutsideTheFieldAreNoReturn) {
  std::array<Vlp16Block, kVlp16Blocks> blocks{};
  blocks[0].records[0].distance_m = 131.07;  // 65535 counts: the largest sent
  blocks[0].records[1].distance_m = 131.072;
  blocks[0].records[2].distance_m = 0.0009;  // rounds to 0 counts
  blocks[0].records[3].distance_m = -1.0;
  blocks[0].records[4].distance_m = 0.0031;  // 1.55 counts round to 2
  blocks[0].azimuth_deg = -0.004;            // -0.4 counts wraps to 35999.6, rounds to 0
  Vlp16DataPacket bytes{};
  encode_vlp16_data_packet(blocks, 0, bytes);
  velodyne::DataPacket p;
  ASSERT_EQ(velodyne::parse_data_packet(bytes, p), velodyne::PacketStatus::kOk);
  EXPECT_EQ(p.blocks[0].distance[0], 65535);
  EXPECT_EQ(p.blocks[0].distance[1], 0);
  EXPECT_EQ(p.blocks[0].distance[2], 0);
  EXPECT_EQ(p.blocks[0].distance[3], 0);
  EXPECT_EQ(p.blocks[0].distance[4], 2);
  EXPECT_EQ(p.blocks[0].azimuth_cdeg, 0);
}

TEST(Vlp16Encoder, BlockBytesFollowTheManual) {
  std::array<Vlp16Block, kVlp16Blocks> blocks{};
  blocks[1].azimuth_deg = 12.34;
  blocks[1].records[0] = {2.0, 7};  // 1000 counts = 0x03E8
  Vlp16DataPacket bytes{};
  encode_vlp16_data_packet(blocks, 0x01020304, bytes);
  EXPECT_EQ(bytes[100], 0xFF);
  EXPECT_EQ(bytes[101], 0xEE);
  EXPECT_EQ(bytes[102], 0xD2);  // 1234 = 0x04D2
  EXPECT_EQ(bytes[103], 0x04);
  EXPECT_EQ(bytes[104], 0xE8);
  EXPECT_EQ(bytes[105], 0x03);
  EXPECT_EQ(bytes[106], 7);
  const std::array<std::uint8_t, 6> tail{0x04, 0x03, 0x02, 0x01, 0x37, 0x22};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(bytes[1200 + i], tail[i]);
}

TEST(Vlp16Encoder, PositionPacketParsesBack) {
  const std::string nmea = "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W*6A";
  Vlp16PositionPacket bytes;
  bytes.fill(0xCC);
  ASSERT_TRUE(encode_vlp16_position_packet(2'000'000'000, 2, nmea, bytes));
  EXPECT_EQ(bytes[0], 0);
  EXPECT_EQ(bytes[198], 0x00);  // 2e9 = 0x77359400
  EXPECT_EQ(bytes[199], 0x94);
  EXPECT_EQ(bytes[200], 0x35);
  EXPECT_EQ(bytes[201], 0x77);
  velodyne::PositionPacket p;
  ASSERT_EQ(velodyne::parse_position_packet(bytes, p), velodyne::PacketStatus::kOk);
  EXPECT_EQ(p.timestamp_us, 2'000'000'000u);
  EXPECT_EQ(p.pps(), velodyne::PpsStatus::kLocked);
  EXPECT_EQ(p.nmea_sentence(), nmea);
  EXPECT_EQ(bytes[511], 0);

  const std::string too_long(kVlp16MaxNmea + 1, 'x');
  bytes.fill(0xCC);
  EXPECT_FALSE(encode_vlp16_position_packet(0, 0, too_long, bytes));
  EXPECT_EQ(bytes[0], 0xCC);
}

}  // namespace
}  // namespace lrodom::sim
