// PcapUdpReader over classic pcap files written byte by byte, and over files that are not
// captures at all.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "capture_files.hpp"
#include "drivers/capture/pcap_udp_reader.hpp"
#include "read_all.hpp"
#include "test_bytes.hpp"

namespace lrodom::drivers::capture {
namespace {

using test::Bytes;
using test::PcapRecord;

constexpr std::uint32_t kSec = 1415644617;
constexpr core::TimeNs kSecNs = core::TimeNs{kSec} * core::kNsPerSec;

Bytes udp_frame(std::uint16_t dst_port, const Bytes& payload, std::uint16_t src_port = 2368) {
  return test::ethernet(0x0800, test::ipv4({}, test::udp(src_port, dst_port, payload)));
}

std::unique_ptr<PcapUdpReader> open_ok(const std::string& path,
                                       std::vector<std::uint16_t> ports = {}) {
  std::string error;
  auto reader = PcapUdpReader::open(path, ports, error);
  EXPECT_NE(reader, nullptr) << error;
  EXPECT_TRUE(error.empty());
  return reader;
}

std::string open_error(const std::string& path) {
  std::string error;
  auto reader = PcapUdpReader::open(path, {}, error);
  EXPECT_EQ(reader, nullptr);
  return error;
}

struct MagicCase {
  bool big_endian;
  bool nanoseconds;
  Bytes first_bytes;  // the magic as it must appear on disk
  std::uint32_t fraction;
  core::TimeNs expected_ns;
};

class ClassicMagic : public ::testing::TestWithParam<MagicCase> {};

TEST_P(ClassicMagic, TimestampsAndPayloads) {
  const MagicCase& c = GetParam();
  const Bytes file = test::classic_pcap(
      c.big_endian, c.nanoseconds, 1,
      {{kSec, c.fraction, udp_frame(2368, {1, 2, 3})}, {kSec + 1, 0, udp_frame(8308, {4, 5})}});
  ASSERT_EQ(Bytes(file.begin(), file.begin() + 4), c.first_bytes);
  test::TempDir dir;
  auto reader = open_ok(dir.write("t.pcap", file));
  ASSERT_NE(reader, nullptr);
  EXPECT_EQ(reader->link_type(), LinkType::kEthernet);
  EXPECT_EQ(reader->file_size(), file.size());
  const test::ReadAll r = test::read_all(*reader);
  EXPECT_EQ(r.last, ReadStatus::kEnd);
  ASSERT_EQ(r.datagrams.size(), 2u);
  EXPECT_EQ(r.datagrams[0].time, c.expected_ns);
  EXPECT_EQ(r.datagrams[0].dst_port, 2368);
  EXPECT_EQ(r.datagrams[0].payload, (Bytes{1, 2, 3}));
  EXPECT_EQ(r.datagrams[0].record_index, 0u);
  EXPECT_EQ(r.datagrams[1].time, kSecNs + core::kNsPerSec);
  EXPECT_EQ(r.datagrams[1].dst_port, 8308);
  EXPECT_EQ(r.datagrams[1].record_index, 1u);
  EXPECT_EQ(r.stats.records, 2u);
  EXPECT_EQ(r.stats.datagrams, 2u);
  EXPECT_EQ(reader->bytes_consumed(), file.size());
}

INSTANTIATE_TEST_SUITE_P(
    AllFour, ClassicMagic,
    ::testing::Values(
        MagicCase{false, false, {0xD4, 0xC3, 0xB2, 0xA1}, 383637, kSecNs + 383637000},
        MagicCase{true, false, {0xA1, 0xB2, 0xC3, 0xD4}, 383637, kSecNs + 383637000},
        MagicCase{false, true, {0x4D, 0x3C, 0xB2, 0xA1}, 383637123, kSecNs + 383637123},
        MagicCase{true, true, {0xA1, 0xB2, 0x3C, 0x4D}, 999999999, kSecNs + 999999999}));

TEST(PcapUdpReader, FiltersByDestinationPort) {
  test::TempDir dir;
  const std::string path =
      dir.write("ports.pcap", test::classic_pcap(false, false, 1,
                                                 {{kSec, 0, udp_frame(2368, {1})},
                                                  {kSec, 1, udp_frame(8308, {2}, 9999)},
                                                  {kSec, 2, udp_frame(2369, {3})}}));
  auto reader = open_ok(path, {8308, 2369});
  test::ReadAll r = test::read_all(*reader);
  ASSERT_EQ(r.datagrams.size(), 2u);
  EXPECT_EQ(r.datagrams[0].src_port, 9999);
  EXPECT_EQ(r.datagrams[0].dst_port, 8308);
  EXPECT_EQ(r.datagrams[0].time, kSecNs + 1000);
  EXPECT_EQ(r.datagrams[1].dst_port, 2369);
  EXPECT_EQ(r.stats.filtered_by_port, 1u);

  std::string error;
  const std::vector<std::uint16_t> nine(9, 1);
  EXPECT_EQ(PcapUdpReader::open(path, nine, error), nullptr);
  EXPECT_EQ(error, path + ": at most 8 UDP ports can be selected, got 9");
}

TEST(PcapUdpReader, SkipsAndCountsWhatIsNotUdp) {
  test::Ipv4Fields tcp;
  tcp.protocol = 6;
  test::TempDir dir;
  auto reader = open_ok(dir.write(
      "mixed.pcap",
      test::classic_pcap(false, false, 1,
                         {{kSec, 0, test::ethernet(0x0806, Bytes(28, 0))},
                          {kSec, 0, test::ethernet(0x0800, test::ipv4(tcp, Bytes(20, 0)))},
                          {kSec, 0, Bytes(5, 0)},
                          {kSec, 0, udp_frame(2368, {7})},
                          {kSec, 0, test::ethernet(0x0800, test::ipv4({}, Bytes{1, 2}))}})));
  const test::ReadAll r = test::read_all(*reader);
  ASSERT_EQ(r.datagrams.size(), 1u);
  EXPECT_EQ(r.datagrams[0].record_index, 3u);
  EXPECT_EQ(r.stats.records, 5u);
  EXPECT_EQ(r.stats.not_ip, 1u);
  EXPECT_EQ(r.stats.not_udp, 1u);
  EXPECT_EQ(r.stats.malformed_link_layer, 1u);
  EXPECT_EQ(r.stats.malformed_udp, 1u);
}

TEST(PcapUdpReader, SnapshotTruncatedRecordIsCounted) {
  const Bytes whole = udp_frame(2368, Bytes(200, 9));
  const Bytes cut(whole.begin(), whole.begin() + 96);
  test::TempDir dir;
  auto reader = open_ok(dir.write(
      "snap.pcap",
      test::classic_pcap(
          false, false, 1,
          {{kSec, 0, cut, static_cast<int>(whole.size())}, {kSec, 5, udp_frame(2368, {1})}}, 96)));
  const test::ReadAll r = test::read_all(*reader);
  ASSERT_EQ(r.datagrams.size(), 1u);
  EXPECT_EQ(r.datagrams[0].record_index, 1u);
  EXPECT_EQ(r.stats.truncated_frames, 1u);
}

TEST(PcapUdpReader, IpTotalLengthAnomalyIsAcceptedAndCounted) {
  test::Ipv4Fields ip;
  ip.total_length = 1234;
  test::TempDir dir;
  auto reader = open_ok(dir.write(
      "quirk.pcap",
      test::classic_pcap(
          false, false, 1,
          {{kSec, 0,
            test::ethernet(0x0800, test::ipv4(ip, test::udp(8308, 8308, Bytes(12, 3))))}})));
  const test::ReadAll r = test::read_all(*reader);
  ASSERT_EQ(r.datagrams.size(), 1u);
  EXPECT_EQ(r.datagrams[0].payload, Bytes(12, 3));
  EXPECT_EQ(r.stats.ip_total_length_exceeds_frame, 1u);
}

TEST(PcapUdpReader, TruncatedFinalRecord) {
  const Bytes file = test::classic_pcap(
      false, false, 1, {{kSec, 0, udp_frame(2368, {1})}, {kSec, 1, udp_frame(2368, Bytes(50, 2))}});
  const std::size_t second_record = 24 + 16 + udp_frame(2368, {1}).size();
  test::TempDir dir;
  // Cut inside the second record's data, then inside its 16-byte header.
  for (std::size_t keep : {file.size() - 10, second_record + 8}) {
    SCOPED_TRACE(keep);
    auto reader =
        open_ok(dir.write("cut.pcap", Bytes(file.begin(), file.begin() + static_cast<long>(keep))));
    const test::ReadAll r = test::read_all(*reader);
    EXPECT_EQ(r.last, ReadStatus::kEnd);
    EXPECT_TRUE(r.error.empty()) << r.error;
    ASSERT_EQ(r.datagrams.size(), 1u);
    EXPECT_EQ(r.stats.records, 1u);
    EXPECT_EQ(r.stats.truncated_final_record, 1u);
    CapturedDatagram d;
    EXPECT_EQ(reader->next(d), ReadStatus::kEnd);  // stays at the end
  }
}

TEST(PcapUdpReader, HeaderOnlyFileIsEmptyCapture) {
  test::TempDir dir;
  auto reader = open_ok(dir.write("none.pcap", test::classic_pcap(false, true, 1, {})));
  const test::ReadAll r = test::read_all(*reader);
  EXPECT_EQ(r.last, ReadStatus::kEnd);
  EXPECT_TRUE(r.datagrams.empty());
  EXPECT_EQ(r.stats.records, 0u);
  EXPECT_EQ(r.stats.truncated_final_record, 0u);
}

TEST(PcapUdpReader, FilesThatAreNotCaptures) {
  test::TempDir dir;
  const std::string text = dir.write("notes.pcap", Bytes{'h', 'e', 'l', 'l', 'o', '\n'});
  EXPECT_EQ(open_error(text), text + ": not a pcap or pcapng file (unknown file format)");
  const std::string empty = dir.write("empty.pcap", Bytes{});
  EXPECT_EQ(open_error(empty), empty + ": empty file, not a pcap or pcapng capture");
  const std::string three = dir.write("three.pcap", Bytes{0xD4, 0xC3, 0xB2});
  EXPECT_EQ(open_error(three), three +
                                   ": truncated dump file; tried to read 4 file header "
                                   "bytes, only got 3");
  const Bytes header = test::classic_pcap(false, false, 1, {});
  const std::string half = dir.write("half.pcap", Bytes(header.begin(), header.begin() + 10));
  EXPECT_EQ(open_error(half).rfind(half + ": truncated dump file", 0), 0u);
  const std::string missing = dir.write("x", Bytes{}) + ".missing";
  EXPECT_EQ(open_error(missing), missing + ": No such file or directory");
}

TEST(PcapUdpReader, UnsupportedLinkTypeIsRefusedAtOpen) {
  test::TempDir dir;
  const std::string path =
      dir.write("wifi.pcap", test::classic_pcap(false, false, 105, {{kSec, 0, Bytes(40, 0)}}));
  EXPECT_EQ(open_error(path),
            path +
                ": link type 105 (IEEE802_11) is not supported; supported: Ethernet, raw IP, "
                "Linux cooked (SLL), raw IPv4, raw IPv6, Linux cooked v2 (SLL2)");
}

TEST(PcapUdpReader, LinkTypesFromTheFileHeader) {
  const Bytes datagram = test::udp(1, 2368, Bytes{0xAA});
  const Bytes v4 = test::ipv4({}, datagram);
  const Bytes v6 = test::ipv6(17, datagram);
  const Bytes sll = test::concat({Bytes{0, 0, 0, 1, 0, 6, 1, 2, 3, 4, 5, 6, 0, 0, 0x08, 0x00}, v4});
  const Bytes sll2 =
      test::concat({Bytes{0x86, 0xDD, 0, 0, 0, 0, 0, 3, 0, 1, 0, 6, 1, 2, 3, 4, 5, 6, 0, 0}, v6});
  struct Case {
    std::uint32_t file_link_type;
    LinkType expected;
    Bytes frame;
  };
  const Case cases[] = {{101, LinkType::kRaw, v6},
                        {228, LinkType::kIpv4, v4},
                        {229, LinkType::kIpv6, v6},
                        {113, LinkType::kLinuxSll, sll},
                        {276, LinkType::kLinuxSll2, sll2}};
  test::TempDir dir;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file_link_type);
    auto reader = open_ok(dir.write(
        "lt.pcap", test::classic_pcap(false, false, c.file_link_type, {{kSec, 0, c.frame}})));
    ASSERT_NE(reader, nullptr);
    EXPECT_EQ(reader->link_type(), c.expected);
    const test::ReadAll r = test::read_all(*reader);
    ASSERT_EQ(r.datagrams.size(), 1u);
    EXPECT_EQ(r.datagrams[0].payload, Bytes{0xAA});
  }
}

TEST(PcapUdpReader, ReassemblesFragmentsAcrossRecords) {
  Bytes payload(40);
  for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(i * 3);
  const Bytes datagram = test::udp(5555, 2368, payload);  // 48 bytes
  const std::span<const std::uint8_t> all(datagram);
  test::Ipv4Fields ip;
  ip.id = 42;
  auto fragment = [&](std::uint16_t flags_offset, std::span<const std::uint8_t> part) {
    test::Ipv4Fields f = ip;
    f.flags_offset = flags_offset;
    return test::ethernet(0x0800, test::ipv4(f, part));
  };
  test::TempDir dir;
  auto reader = open_ok(dir.write(
      "frag.pcap",
      test::classic_pcap(false, true, 1,
                         {{kSec, 100, fragment(0x2000 | 2, all.subspan(16, 16))},
                          {kSec, 200, udp_frame(2368, {1})},
                          {kSec, 300, fragment(4, all.subspan(32))},
                          {kSec, 400, fragment(0x2000, all.first(16))},
                          {kSec, 500, fragment(0x2000, Bytes(8, 0))}})));  // never completed
  const test::ReadAll r = test::read_all(*reader);
  ASSERT_EQ(r.datagrams.size(), 2u);
  EXPECT_EQ(r.datagrams[1].src_port, 5555);
  EXPECT_EQ(r.datagrams[1].payload, payload);
  EXPECT_EQ(r.datagrams[1].record_index, 3u);  // the fragment that completed it
  EXPECT_EQ(r.datagrams[1].time, kSecNs + 400);
  EXPECT_EQ(r.stats.reassembly.fragments_received, 4u);
  EXPECT_EQ(r.stats.reassembly.datagrams_reassembled, 1u);
  EXPECT_EQ(r.stats.reassembly.datagrams_dropped_incomplete, 1u);
}

TEST(PcapUdpReader, AbandonedFragmentTimesOutOnLaterRecords) {
  test::Ipv4Fields first;
  first.flags_offset = 0x2000;
  test::TempDir dir;
  auto reader = open_ok(dir.write(
      "lost.pcap",
      test::classic_pcap(false, false, 1,
                         {{kSec, 0, test::ethernet(0x0800, test::ipv4(first, Bytes(16, 1)))},
                          {kSec + 2, 0, udp_frame(2368, {1})}})));
  const test::ReadAll r = test::read_all(*reader);
  EXPECT_EQ(r.datagrams.size(), 1u);
  EXPECT_EQ(r.stats.reassembly.datagrams_dropped_timeout, 1u);  // default timeout: 1 s
  EXPECT_EQ(r.stats.reassembly.datagrams_dropped_incomplete, 0u);
}

TEST(PcapUdpReader, OpensAStream) {
  const Bytes file = test::classic_pcap(true, true, 1, {{kSec, 7, udp_frame(2368, {5, 6})}});
  Bytes copy = file;
  std::FILE* stream = fmemopen(copy.data(), copy.size(), "rb");
  ASSERT_NE(stream, nullptr);
  std::string error;
  auto reader = PcapUdpReader::open(stream, "memory", {}, error);
  ASSERT_NE(reader, nullptr) << error;
  EXPECT_EQ(reader->file_size(), file.size());
  const test::ReadAll r = test::read_all(*reader);
  ASSERT_EQ(r.datagrams.size(), 1u);
  EXPECT_EQ(r.datagrams[0].time, kSecNs + 7);
  EXPECT_EQ(reader->bytes_consumed(), file.size());

  Bytes text = {'n', 'o', 'p', 'e', '!'};
  EXPECT_EQ(PcapUdpReader::open(fmemopen(text.data(), text.size(), "rb"), "memory", {}, error),
            nullptr);
  EXPECT_EQ(error, "memory: not a pcap or pcapng file (unknown file format)");
  EXPECT_EQ(PcapUdpReader::open(static_cast<std::FILE*>(nullptr), "nothing", {}, error), nullptr);
  EXPECT_EQ(error, "nothing: no stream to read");
}

}  // namespace
}  // namespace lrodom::drivers::capture
