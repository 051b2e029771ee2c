// The real HDL-32E capture (test/data/README.md): counts, sizes and times known from the file
// itself, independently of this code.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "drivers/capture/pcap_udp_reader.hpp"
#include "read_all.hpp"

namespace lrodom::drivers::capture {
namespace {

constexpr const char* kCapture = "test/data/hdl32e_real_capture.pcap";

TEST(RealCapture, Hdl32eDataAndPositionPackets) {
  std::string error;
  const std::uint16_t ports[] = {2368, 8308};
  auto reader = PcapUdpReader::open(kCapture, ports, error);
  ASSERT_NE(reader, nullptr) << error;
  EXPECT_EQ(reader->link_type(), LinkType::kEthernet);
  EXPECT_EQ(reader->file_size(), 115320u);
  const test::ReadAll r = test::read_all(*reader);
  EXPECT_EQ(r.last, ReadStatus::kEnd) << r.error;
  ASSERT_EQ(r.datagrams.size(), 100u);

  std::size_t data = 0;
  std::size_t position = 0;
  for (std::size_t i = 0; i < r.datagrams.size(); ++i) {
    const test::Delivered& d = r.datagrams[i];
    EXPECT_EQ(d.record_index, i);
    if (i > 0) {
      EXPECT_GT(d.time, r.datagrams[i - 1].time);
    }
    if (d.dst_port == 2368) {
      ++data;
      ASSERT_EQ(d.payload.size(), 1206u);
      EXPECT_EQ(d.payload[0], 0xFF);  // first block flag, FF EE on the wire
      EXPECT_EQ(d.payload[1], 0xEE);
      EXPECT_EQ(d.payload[1204], 0x37);  // factory bytes: strongest return, HDL-32E
      EXPECT_EQ(d.payload[1205], 0x21);
    } else {
      EXPECT_EQ(d.dst_port, 8308);
      EXPECT_EQ(d.payload.size(), 512u);
      ++position;
    }
  }
  EXPECT_EQ(data, 84u);
  EXPECT_EQ(position, 16u);
  EXPECT_EQ(r.datagrams.front().time, 1'415'644'617'383'637'000);
  EXPECT_EQ(r.datagrams.back().time, 1'415'644'617'494'049'000);
  EXPECT_EQ(r.datagrams[3].dst_port, 8308);  // the first position packet is record 3
  EXPECT_EQ(r.datagrams[3].time, 1'415'644'617'386'728'000);

  EXPECT_EQ(r.stats.records, 100u);
  EXPECT_EQ(r.stats.datagrams, 100u);
  // The position packets claim an IPv4 total length of 1234 in 554-byte frames.
  EXPECT_EQ(r.stats.ip_total_length_exceeds_frame, 16u);
  EXPECT_EQ(r.stats.truncated_frames, 0u);
  EXPECT_EQ(reader->bytes_consumed(), 115320u);
}

TEST(RealCapture, PortFilterKeepsOnlyDataPackets) {
  std::string error;
  const std::uint16_t ports[] = {2368};
  auto reader = PcapUdpReader::open(kCapture, ports, error);
  ASSERT_NE(reader, nullptr) << error;
  const test::ReadAll r = test::read_all(*reader);
  EXPECT_EQ(r.datagrams.size(), 84u);
  EXPECT_EQ(r.stats.filtered_by_port, 16u);
}

}  // namespace
}  // namespace lrodom::drivers::capture
