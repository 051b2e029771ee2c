#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "drivers/capture/pcap_udp_reader.hpp"
#include "tools/sim/wire/pcap_writer.hpp"

namespace lrodom::sim {
namespace {

using drivers::capture::CapturedDatagram;
using drivers::capture::PcapUdpReader;
using drivers::capture::ReadStatus;

const MacAddress kLidarMac{0x60, 0x76, 0x88, 0x00, 0x00, 0x01};
const UdpEndpoint kLidar{{192, 168, 1, 201}, 2368};
const UdpEndpoint kBroadcast{{255, 255, 255, 255}, 2368};

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "sim_wire_" + name; }

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes three datagrams: two to the data port, one to the position port.
void write_sample(const std::string& path) {
  std::string error;
  auto writer = PcapWriter::open(path, error);
  ASSERT_TRUE(writer) << error;
  const std::vector<std::uint8_t> a(1206, 0xAB);
  const std::array<std::uint8_t, 3> b{1, 2, 3};
  const std::vector<std::uint8_t> c(512, 0x5A);
  ASSERT_TRUE(writer->write_udp(1'700'000'000'123'456'789, kLidar, kBroadcast, kLidarMac, a));
  ASSERT_TRUE(writer->write_udp(1'700'000'000'999'999'999, kLidar, kBroadcast, kLidarMac, b));
  ASSERT_TRUE(writer->write_udp(1'700'000'001'000'000'001, {{192, 168, 1, 201}, 8308},
                                {{255, 255, 255, 255}, 8308}, kLidarMac, c));
  EXPECT_EQ(writer->records_written(), 3u);
  ASSERT_TRUE(writer->close()) << writer->error();
}

TEST(PcapWriter, LibpcapReadsBackTimesPortsAndPayloads) {
  const std::string path = temp_path("readback.pcap");
  write_sample(path);
  std::string error;
  auto reader = PcapUdpReader::open(path, {}, error);
  ASSERT_TRUE(reader) << error;
  CapturedDatagram d;
  ASSERT_EQ(reader->next(d), ReadStatus::kDatagram);
  EXPECT_EQ(d.capture_time_ns, 1'700'000'000'123'456'789);
  EXPECT_EQ(d.src_port, 2368);
  EXPECT_EQ(d.dst_port, 2368);
  ASSERT_EQ(d.payload.size(), 1206u);
  EXPECT_EQ(d.payload[0], 0xAB);
  EXPECT_EQ(d.payload[1205], 0xAB);
  ASSERT_EQ(reader->next(d), ReadStatus::kDatagram);
  EXPECT_EQ(d.capture_time_ns, 1'700'000'000'999'999'999);
  EXPECT_EQ(std::vector<std::uint8_t>(d.payload.begin(), d.payload.end()),
            (std::vector<std::uint8_t>{1, 2, 3}));
  ASSERT_EQ(reader->next(d), ReadStatus::kDatagram);
  EXPECT_EQ(d.capture_time_ns, 1'700'000'001'000'000'001);
  EXPECT_EQ(d.src_port, 8308);
  EXPECT_EQ(d.dst_port, 8308);
  EXPECT_EQ(d.payload.size(), 512u);
  EXPECT_EQ(reader->next(d), ReadStatus::kEnd);
  EXPECT_EQ(reader->link_type(), drivers::capture::LinkType::kEthernet);
}

TEST(PcapWriter, HeadersAreTheBytesTheStandardsDefine) {
  const std::string path = temp_path("headers.pcap");
  write_sample(path);
  const std::vector<std::uint8_t> file = read_file(path);
  // File header: nanosecond magic, little-endian; version 2.4; snaplen 65535; Ethernet.
  ASSERT_GE(file.size(), 24u + 16u + 42u + 1206u);
  EXPECT_EQ(std::vector<std::uint8_t>(file.begin(), file.begin() + 8),
            (std::vector<std::uint8_t>{0x4D, 0x3C, 0xB2, 0xA1, 2, 0, 4, 0}));
  EXPECT_EQ(file[16], 0xFF);
  EXPECT_EQ(file[17], 0xFF);
  EXPECT_EQ(file[20], 1);
  // Record header: 1700000000 s = 0x6553F100, 123456789 ns = 0x075BCD15, 1248 bytes twice.
  const std::vector<std::uint8_t> record(file.begin() + 24, file.begin() + 40);
  EXPECT_EQ(record, (std::vector<std::uint8_t>{0x00, 0xF1, 0x53, 0x65, 0x15, 0xCD, 0x5B, 0x07, 0xE0,
                                               0x04, 0, 0, 0xE0, 0x04, 0, 0}));
  const std::uint8_t* eth = file.data() + 40;
  for (int i = 0; i < 6; ++i) EXPECT_EQ(eth[i], 0xFF);
  EXPECT_EQ(eth[6], 0x60);
  EXPECT_EQ(eth[12], 0x08);
  EXPECT_EQ(eth[13], 0x00);
  const std::uint8_t* ip = eth + 14;
  EXPECT_EQ(ip[0], 0x45);
  EXPECT_EQ((ip[2] << 8) | ip[3], 20 + 8 + 1206);
  EXPECT_EQ((ip[4] << 8) | ip[5], 0);       // first IP id
  EXPECT_EQ((ip[6] << 8) | ip[7], 0x4000);  // DF, offset 0
  EXPECT_EQ(ip[8], 64);
  EXPECT_EQ(ip[9], 17);
  // A correct header sums, checksum included, to FFFF in one's complement.
  std::uint32_t sum = 0;
  for (int i = 0; i < 20; i += 2) sum += static_cast<std::uint32_t>((ip[i] << 8) | ip[i + 1]);
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  EXPECT_EQ(sum, 0xFFFFu);
  // So does the UDP datagram with its pseudo-header (addresses, protocol, length).
  const std::uint8_t* udp = ip + 20;
  std::uint32_t udp_sum = 17 + 8 + 1206;
  for (int i = 12; i < 20; i += 2) udp_sum += static_cast<std::uint32_t>((ip[i] << 8) | ip[i + 1]);
  for (int i = 0; i < 8 + 1206; i += 2) {
    udp_sum += static_cast<std::uint32_t>((udp[i] << 8) | udp[i + 1]);
  }
  while (udp_sum >> 16) udp_sum = (udp_sum & 0xFFFF) + (udp_sum >> 16);
  EXPECT_EQ(udp_sum, 0xFFFFu);
  // The second frame carries the next IP id.
  const std::uint8_t* ip2 = file.data() + 40 + 14 + 20 + 8 + 1206 + 16 + 14;
  EXPECT_EQ((ip2[4] << 8) | ip2[5], 1);
}

TEST(PcapWriter, ChecksumOfRfc1071Example) {
  // RFC 1071 section 3: the words 0001 f203 f4f5 f6f7 sum to ddf2.
  const std::array<std::uint8_t, 8> words{0x00, 0x01, 0xF2, 0x03, 0xF4, 0xF5, 0xF6, 0xF7};
  EXPECT_EQ(ones_complement_sum(words), 0xDDF2);
}

TEST(PcapWriter, SameCallsGiveIdenticalFiles) {
  const std::string a = temp_path("same_a.pcap");
  const std::string b = temp_path("same_b.pcap");
  write_sample(a);
  write_sample(b);
  EXPECT_EQ(read_file(a), read_file(b));
}

TEST(PcapWriter, RefusesWhatPcapCannotHoldWithAMessage) {
  std::string error;
  EXPECT_FALSE(PcapWriter::open("/nonexistent-dir/x.pcap", error));
  EXPECT_EQ(error.rfind("/nonexistent-dir/x.pcap: cannot create", 0), 0u) << error;

  const std::string path = temp_path("refuse.pcap");
  auto writer = PcapWriter::open(path, error);
  ASSERT_TRUE(writer) << error;
  const std::array<std::uint8_t, 1> one{0};
  EXPECT_FALSE(writer->write_udp(-1, kLidar, kBroadcast, kLidarMac, one));
  EXPECT_NE(writer->error().find("outside pcap's range"), std::string_view::npos);
  const std::vector<std::uint8_t> huge(kMaxUdpPayload + 1, 0);
  EXPECT_FALSE(writer->write_udp(0, kLidar, kBroadcast, kLidarMac, huge));
  EXPECT_NE(writer->error().find("larger than a frame"), std::string_view::npos);
  const std::vector<std::uint8_t> largest(kMaxUdpPayload, 0);
  EXPECT_TRUE(writer->write_udp(0, kLidar, kBroadcast, kLidarMac, largest));
  EXPECT_TRUE(writer->close());
  EXPECT_FALSE(writer->write_udp(0, kLidar, kBroadcast, kLidarMac, one));
}

TEST(PcapWriter, FullDiskIsReportedAtCloseOrWrite) {
  std::string error;
  auto writer = PcapWriter::open("/dev/full", error);
  ASSERT_TRUE(writer) << error;  // the header sits in stdio's buffer
  const std::vector<std::uint8_t> payload(1206, 0);
  bool ok = true;
  for (int i = 0; i < 100 && ok; ++i)
    ok = writer->write_udp(0, kLidar, kBroadcast, kLidarMac, payload);
  if (ok) ok = writer->close();
  EXPECT_FALSE(ok);
  EXPECT_NE(writer->error().find("/dev/full: No space left on device"), std::string_view::npos)
      << writer->error();
}

}  // namespace
}  // namespace lrodom::sim
