// Geometry and timing of decoded returns: the genuine VLP-16 packet against the values in its
// provenance note (computed with the ROS VLP-16 algorithm), and hand-built packets against
// hand-computed values from the manuals' firing tables.

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <vector>

#include "drivers/velodyne/packet_decoder.hpp"
#include "test/drivers/velodyne/synthetic_packets.hpp"

namespace lrodom::drivers::velodyne {
namespace {

using core::EchoKind;
using core::LidarModel;
using core::ReturnMode;
using test::encode_data_packet;
using test::SyntheticBlock;

DataPacket parse(const std::vector<std::uint8_t>& bytes) {
  DataPacket p{};
  EXPECT_EQ(parse_data_packet(bytes, p), PacketStatus::kOk);
  return p;
}

const DecodedReturn* find_return(const DecodedPacket& d, std::uint32_t time_ns, int ring,
                                 EchoKind echo = EchoKind::kStrongest) {
  for (std::size_t i = 0; i < d.count; ++i) {
    const auto& r = d.returns[i];
    if (r.time_offset_ns == time_ns && r.ring == ring && r.echo == echo) return &r;
  }
  return nullptr;
}

std::array<SyntheticBlock, 12> blocks_from(std::array<std::uint16_t, 12> azimuths,
                                           std::uint16_t distance) {
  std::array<SyntheticBlock, 12> blocks{};
  for (std::size_t b = 0; b < 12; ++b) {
    blocks[b].azimuth_cdeg = azimuths[b];
    blocks[b].distance.fill(distance);
    blocks[b].reflectivity.fill(50);
  }
  return blocks;
}

TEST(PacketDecoder, GenuineVlp16PacketMatchesKnownPoints) {
  std::ifstream in("test/data/vlp16_single_packet.bin", std::ios::binary);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
  const DataPacket p = parse(bytes);
  DecodedPacket d;
  decode_returns(p, *find_model_spec(LidarModel::kVlp16), ReturnMode::kStrongest, d);

  struct Known {
    std::uint32_t time_ns;
    int ring;
    std::uint16_t azimuth_cdeg;
    float reflectivity;
    float x, y, z;
  };
  // Block 0, channels 0, 1, 15, 31 (README of the fixture). Laser 0 is -15 deg (ring 0),
  // laser 1 is +1 deg (ring 8), laser 15 is +15 deg (ring 15).
  const Known known[] = {
      {0, 0, 35695, 66, 0.7581f, 0.0404f, -0.2034f},
      {2304, 8, 35696, 40, 1.3958f, 0.0741f, 0.0244f},
      {34560, 15, 35707, 97, 2.2496f, 0.1151f, 0.6036f},
      {89856, 15, 35726, 97, 2.2422f, 0.1073f, 0.6015f},
  };
  for (const Known& k : known) {
    const DecodedReturn* r = find_return(d, k.time_ns, k.ring);
    ASSERT_NE(r, nullptr) << k.time_ns;
    EXPECT_EQ(r->azimuth_cdeg, k.azimuth_cdeg);
    EXPECT_EQ(r->reflectivity, k.reflectivity);
    EXPECT_NEAR(r->x, k.x, 1.5e-4);
    EXPECT_NEAR(r->y, k.y, 1.5e-4);
    EXPECT_NEAR(r->z, k.z, 1.5e-4);
  }
  // Channel 16: the second firing sequence of block 0 at 55.296 us, azimuth 357.14 deg.
  const DecodedReturn* second = find_return(d, 55296, 0);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(second->azimuth_cdeg, 35714);
  // Returns come out in firing-time order.
  for (std::size_t i = 1; i < d.count; ++i) {
    EXPECT_LE(d.returns[i - 1].time_offset_ns, d.returns[i].time_offset_ns);
  }
  EXPECT_EQ(d.count + d.invalid_returns, 384u);
}

TEST(PacketDecoder, AzimuthWrapsBetweenBlocksAndLastBlockUsesPreviousStep) {
  // The fixture's block azimuths: block 7 (359.71 deg) to block 8 (0.11 deg) wraps.
  const auto blocks = blocks_from(
      {35695, 35733, 35773, 35813, 35853, 35891, 35931, 35971, 11, 49, 90, 129}, 5000);
  const DataPacket p = parse(encode_data_packet(blocks, 0, kReturnStrongest, kProductVlp16));
  DecodedPacket d;
  decode_returns(p, *find_model_spec(LidarModel::kVlp16), ReturnMode::kStrongest, d);
  ASSERT_EQ(d.count, 384u);
  // Block 7, channel 31: fires (55.296 + 15 x 2.304) / 110.592 = 0.8125 of the way to block 8,
  // 35971 + 0.8125 x 40 = 36003.5 -> 36004 -> wraps to 4; at 7 x 110.592 + 89.856 = 864 us.
  const DecodedReturn* wrapped = find_return(d, 864000, 15);
  ASSERT_NE(wrapped, nullptr);
  EXPECT_EQ(wrapped->azimuth_cdeg, 4);
  EXPECT_EQ(wrapped->firing_azimuth_cdeg, 4);
  // Block 11 has no successor: it advances like block 10 -> 11 (39). Channel 16 is half way:
  // 129 + 19.5 -> 149, at 11 x 110.592 + 55.296 = 1271.808 us.
  const DecodedReturn* last = find_return(d, 1271808, 0);
  ASSERT_NE(last, nullptr);
  EXPECT_EQ(last->azimuth_cdeg, 149);
}

TEST(PacketDecoder, Hdl32eTimingGeometryAndRings) {
  std::array<std::uint16_t, 12> az{};
  for (int b = 0; b < 12; ++b) az[b] = static_cast<std::uint16_t>(9000 + 17 * b);
  const DataPacket p = parse(encode_data_packet(blocks_from(az, 5000), 0, kReturnStrongest,
                                                kProductHdl32e));
  DecodedPacket d;
  decode_returns(p, *find_model_spec(LidarModel::kHdl32e), ReturnMode::kStrongest, d);
  ASSERT_EQ(d.count, 384u);
  // Laser 0 (-30.67 deg, lowest: ring 0) at azimuth 90 deg clockwise, i.e. to the right.
  const DecodedReturn* r0 = find_return(d, 0, 0);
  ASSERT_NE(r0, nullptr);
  EXPECT_NEAR(r0->x, 0.0, 1e-5);
  EXPECT_NEAR(r0->y, -8.601195, 1e-4);
  EXPECT_NEAR(r0->z, -5.100926, 1e-4);
  // Block 3, laser 31 (+10.67 deg, ring 31): 3 x 46.08 + 31 x 1.152 = 173.952 us; azimuth
  // 9051 + 17 x 35.712 / 46.08 = 9064.2 -> 9064.
  const DecodedReturn* r31 = find_return(d, 173952, 31);
  ASSERT_NE(r31, nullptr);
  EXPECT_EQ(r31->azimuth_cdeg, 9064);
  EXPECT_NEAR(r31->x, -0.109767, 1e-4);
  EXPECT_NEAR(r31->y, -9.826486, 1e-4);
  EXPECT_NEAR(r31->z, 1.851521, 1e-4);
  // Laser 1 (-9.33 deg) sits above the 16 lasers from -30.67 to -10.67 deg: ring 16.
  EXPECT_NE(find_return(d, 1152, 16), nullptr);
}

TEST(PacketDecoder, Vlp32cPairedFiringAzimuthOffsetsAndFourMillimetreUnits) {
  std::array<std::uint16_t, 12> az{};
  for (int b = 0; b < 12; ++b) az[b] = static_cast<std::uint16_t>(18000 + 20 * b);
  const DataPacket p = parse(encode_data_packet(blocks_from(az, 2500), 0, kReturnStrongest,
                                                kProductVlp32c));
  const ModelSpec& spec = *find_model_spec(LidarModel::kVlp32c);
  DecodedPacket d;
  decode_returns(p, spec, ReturnMode::kStrongest, d);
  ASSERT_EQ(d.count, 384u);
  // Record 5 is laser 5 (0 deg, azimuth offset -1.4 deg), in pair 2: 2 x 2.304 = 4.608 us;
  // firing azimuth 18000 + 20 x 4.608 / 55.296 = 18001.7 -> 18002, beam 18002 - 140 = 17862.
  const DecodedReturn* r = find_return(d, 4608, spec.ring_of_laser[5]);
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->firing_azimuth_cdeg, 18002);
  EXPECT_EQ(r->azimuth_cdeg, 17862);
  EXPECT_NEAR(r->x, -9.997100, 1e-4);  // 2500 x 4 mm = 10 m
  EXPECT_NEAR(r->y, -0.240832, 1e-4);
  EXPECT_NEAR(r->z, 0.0, 1e-5);
  // Record 0 (laser 0, -25 deg, offset +1.4 deg) fires with record 1 at 0 us; the lowest beam.
  const DecodedReturn* low = find_return(d, 0, 0);
  ASSERT_NE(low, nullptr);
  EXPECT_EQ(low->azimuth_cdeg, 18140);
  EXPECT_NEAR(low->x, -9.060372, 1e-4);
  EXPECT_NEAR(low->y, 0.221431, 1e-4);
  EXPECT_NEAR(low->z, -4.226183, 1e-4);
  // Block 1 starts one firing sequence later: 55.296 us.
  EXPECT_NE(find_return(d, 55296, 0), nullptr);
}

TEST(PacketDecoder, PuckHiResElevationsGiveRings) {
  const ModelSpec& spec = *find_model_spec(LidarModel::kPuckHiRes);
  EXPECT_EQ(spec.ring_of_laser[0], 0);   // -10 deg
  EXPECT_EQ(spec.ring_of_laser[1], 8);   // +0.667 deg
  EXPECT_EQ(spec.ring_of_laser[14], 7);  // -0.667 deg
  EXPECT_EQ(spec.ring_of_laser[15], 15); // +10 deg
  std::array<std::uint16_t, 12> az{};
  for (int b = 0; b < 12; ++b) az[b] = static_cast<std::uint16_t>(40 * b);
  const DataPacket p = parse(encode_data_packet(blocks_from(az, 5000), 0, kReturnStrongest,
                                                kProductPuckHiRes));
  DecodedPacket d;
  decode_returns(p, spec, ReturnMode::kStrongest, d);
  const DecodedReturn* top = find_return(d, 34560, 15);
  ASSERT_NE(top, nullptr);
  EXPECT_NEAR(top->z, 10.0 * std::sin(10.0 * M_PI / 180.0), 1e-4);
}

TEST(PacketDecoder, DualReturnPairsShareFiringTimesAndDeduplicate) {
  std::array<SyntheticBlock, 12> blocks{};
  for (int b = 0; b < 12; ++b) {
    blocks[b].azimuth_cdeg = static_cast<std::uint16_t>(1000 + 40 * (b / 2));
    // Even blocks carry the last echo (10 m), odd blocks the strongest (5 m).
    blocks[b].distance.fill(b % 2 == 0 ? 5000 : 2500);
    blocks[b].reflectivity.fill(b % 2 == 0 ? 10 : 90);
    blocks[b].distance[3] = 3000;  // record 3: both echoes the same
    blocks[b].reflectivity[3] = 42;
  }
  const DataPacket p = parse(encode_data_packet(blocks, 0, kReturnDual, kProductVlp16));
  DecodedPacket d;
  decode_returns(p, *find_model_spec(LidarModel::kVlp16), ReturnMode::kDual, d);
  EXPECT_EQ(d.count, 6u * (31 * 2 + 1));
  EXPECT_EQ(d.invalid_returns, 0u);
  // Pair 1 (blocks 2 and 3) fires at 110.592 us, not 2 x 110.592.
  const DecodedReturn* last = find_return(d, 110592, 0, EchoKind::kLast);
  const DecodedReturn* strongest = find_return(d, 110592, 0, EchoKind::kStrongest);
  ASSERT_NE(last, nullptr);
  ASSERT_NE(strongest, nullptr);
  EXPECT_NEAR(std::hypot(last->x, last->y, last->z), 10.0, 1e-4);
  EXPECT_NEAR(std::hypot(strongest->x, strongest->y, strongest->z), 5.0, 1e-4);
  EXPECT_EQ(strongest->reflectivity, 90);
  // Record 3 (laser 3, +3 deg: ring 9) once, as both echoes.
  EXPECT_NE(find_return(d, 3 * 2304, 9, EchoKind::kStrongestAndLast), nullptr);
  // Interpolation runs to the next pair (block 0 -> block 2: 40): record 16 is half way.
  const DecodedReturn* mid = find_return(d, 55296, 0, EchoKind::kLast);
  ASSERT_NE(mid, nullptr);
  EXPECT_EQ(mid->azimuth_cdeg, 1020);
  for (std::size_t i = 1; i < d.count; ++i) {
    EXPECT_LE(d.returns[i - 1].time_offset_ns, d.returns[i].time_offset_ns);
  }
}

TEST(PacketDecoder, LastReturnModeAndMissingEchoes) {
  auto blocks = blocks_from({0, 40, 80, 120, 160, 200, 240, 280, 320, 360, 400, 440}, 5000);
  blocks[4].distance[7] = 0;
  blocks[9].distance[0] = 0;
  const DataPacket p = parse(encode_data_packet(blocks, 0, kReturnLast, kProductVlp16));
  EXPECT_EQ(return_mode_from_byte(p.return_mode), ReturnMode::kLast);
  DecodedPacket d;
  decode_returns(p, *find_model_spec(LidarModel::kVlp16), ReturnMode::kLast, d);
  EXPECT_EQ(d.count, 382u);
  EXPECT_EQ(d.invalid_returns, 2u);
  for (std::size_t i = 0; i < d.count; ++i) EXPECT_EQ(d.returns[i].echo, EchoKind::kLast);
}

TEST(PacketDecoder, UnknownReturnModeDecodesNothing) {
  EXPECT_EQ(return_mode_from_byte(0x00), ReturnMode::kUnknown);
  EXPECT_EQ(return_mode_from_byte(0x3B), ReturnMode::kUnknown);
  const DataPacket p = parse(encode_data_packet(blocks_from({}, 5000), 0, 0, kProductVlp16));
  DecodedPacket d;
  decode_returns(p, *find_model_spec(LidarModel::kVlp16), ReturnMode::kUnknown, d);
  EXPECT_EQ(d.count, 0u);
}

TEST(PacketDecoder, PacketDurationsFromTheManuals) {
  EXPECT_NEAR(packet_duration_us(*find_model_spec(LidarModel::kVlp16), ReturnMode::kStrongest),
              1327.104, 1e-9);
  EXPECT_NEAR(packet_duration_us(*find_model_spec(LidarModel::kVlp16), ReturnMode::kDual),
              663.552, 1e-9);
  EXPECT_NEAR(packet_duration_us(*find_model_spec(LidarModel::kHdl32e), ReturnMode::kLast),
              552.96, 1e-9);
  EXPECT_NEAR(packet_duration_us(*find_model_spec(LidarModel::kVlp32c), ReturnMode::kStrongest),
              663.552, 1e-9);
}

TEST(PacketDecoder, ProductIdsAndNames) {
  EXPECT_EQ(model_from_product_id(0x22), LidarModel::kVlp16);
  EXPECT_EQ(model_from_product_id(0x24), LidarModel::kPuckHiRes);
  EXPECT_EQ(model_from_product_id(0x21), LidarModel::kHdl32e);
  EXPECT_EQ(model_from_product_id(0x28), LidarModel::kVlp32c);
  EXPECT_EQ(model_from_product_id(0xA1), LidarModel::kUnknown);
  EXPECT_EQ(parse_model_name("VLP-16"), LidarModel::kVlp16);
  EXPECT_EQ(parse_model_name("puck_hires"), LidarModel::kPuckHiRes);
  EXPECT_EQ(parse_model_name("hdl32e"), LidarModel::kHdl32e);
  EXPECT_EQ(parse_model_name("VLP-32C"), LidarModel::kVlp32c);
  EXPECT_EQ(parse_model_name("vls128"), std::nullopt);
}

}  // namespace
}  // namespace lrodom::drivers::velodyne
