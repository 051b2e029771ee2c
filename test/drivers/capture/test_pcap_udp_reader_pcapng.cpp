// PcapUdpReader over pcapng files written byte by byte. These tests pin down what libpcap 1.10
// does with several sections, several interfaces and per-interface timestamp resolutions (the
// behaviour pcap_udp_reader.hpp documents).

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "capture_files.hpp"
#include "drivers/capture/pcap_udp_reader.hpp"
#include "read_all.hpp"
#include "test_bytes.hpp"

namespace lrodom::drivers::capture {
namespace {

using test::Bytes;
using test::PcapngWriter;

constexpr std::uint64_t kSec = 1415644617;
constexpr core::TimeNs kSecNs = core::TimeNs{kSec} * core::kNsPerSec;

Bytes udp_frame(std::uint16_t dst_port, std::uint8_t marker) {
  return test::ethernet(0x0800, test::ipv4({}, test::udp(2368, dst_port, Bytes{marker})));
}

test::ReadAll read_file(const Bytes& file) {
  test::TempDir dir;
  std::string error;
  auto reader = PcapUdpReader::open(dir.write("t.pcapng", file), {}, error);
  EXPECT_NE(reader, nullptr) << error;
  if (reader == nullptr) return {};
  return test::read_all(*reader);
}

TEST(Pcapng, SectionsInterfacesAndResolutions) {
  PcapngWriter w;
  w.section()
      .interface(1, 6)  // section 1, interface 0: microseconds
      .interface(1, 9)  // section 1, interface 1: nanoseconds
      .packet(0, kSec * 1'000'000 + 383637, udp_frame(2368, 1))
      .name_resolution()
      .packet(1, kSec * 1'000'000'000 + 383637123, udp_frame(2368, 2))
      .section()
      .interface(1, 0x8A)  // section 2, interface 0: 2^-10 s
      .interface(1)        // section 2, interface 1: no if_tsresol, so microseconds
      .packet(0, kSec * 1024 + 512, udp_frame(8308, 3))
      .packet(0, kSec * 1024 + 1, udp_frame(8308, 4))
      .packet(1, (kSec + 1) * 1'000'000 + 1, udp_frame(2368, 5));
  const test::ReadAll r = read_file(w.bytes());
  EXPECT_EQ(r.last, ReadStatus::kEnd) << r.error;
  ASSERT_EQ(r.datagrams.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(r.datagrams[i].payload, Bytes{static_cast<std::uint8_t>(i + 1)});
    EXPECT_EQ(r.datagrams[i].record_index, i);
  }
  EXPECT_EQ(r.datagrams[0].time, kSecNs + 383'637'000);
  EXPECT_EQ(r.datagrams[1].time, kSecNs + 383'637'123);
  EXPECT_EQ(r.datagrams[2].time, kSecNs + 500'000'000);
  // 1/1024 s is 976562.5 ns; libpcap scales binary fractions with integer division.
  EXPECT_EQ(r.datagrams[3].time, kSecNs + 976'562);
  // Interface numbers restart in each section: interface 1 here is section 2's microsecond
  // interface, not section 1's nanosecond one.
  EXPECT_EQ(r.datagrams[4].time, kSecNs + core::kNsPerSec + 1'000);
}

TEST(Pcapng, BigEndianSection) {
  PcapngWriter w(true);
  w.section().interface(1, 9).packet(0, kSec * 1'000'000'000 + 5, udp_frame(2368, 9));
  ASSERT_EQ(Bytes(w.bytes().begin() + 8, w.bytes().begin() + 12), (Bytes{0x1A, 0x2B, 0x3C, 0x4D}));
  const test::ReadAll r = read_file(w.bytes());
  ASSERT_EQ(r.datagrams.size(), 1u);
  EXPECT_EQ(r.datagrams[0].time, kSecNs + 5);
}

// libpcap gives a capture one link type: an interface of another type, in the same section or
// a later one, is an error when libpcap reaches its description block.
TEST(Pcapng, InterfaceWithAnotherLinkTypeEndsTheRead) {
  const Bytes sll_frame = test::concat({Bytes{0, 0, 0, 1, 0, 6, 1, 2, 3, 4, 5, 6, 0, 0, 8, 0},
                                        test::ipv4({}, test::udp(1, 2368, Bytes{7}))});
  PcapngWriter same_section;
  same_section.section()
      .interface(1, 9)
      .packet(0, 1, udp_frame(2368, 1))
      .interface(113, 9)
      .packet(1, 2, sll_frame);
  PcapngWriter later_section;
  later_section.section()
      .interface(1, 9)
      .packet(0, 1, udp_frame(2368, 1))
      .section()
      .interface(113, 9)
      .packet(0, 2, sll_frame);
  for (const PcapngWriter* w : {&same_section, &later_section}) {
    const test::ReadAll r = read_file(w->bytes());
    EXPECT_EQ(r.last, ReadStatus::kError);
    ASSERT_EQ(r.datagrams.size(), 1u);
    EXPECT_NE(r.error.find(": record 1: an interface has a type 113 different from the type of "
                           "the first interface"),
              std::string::npos)
        << r.error;
  }
}

// libpcap 1.10 compares a later interface's LINKTYPE_ value with the first one's DLT_ value,
// and LINKTYPE_RAW (101) maps to DLT_RAW (12 on Linux): a second raw-IP interface is refused
// although its type is the same. One raw interface per file reads fine.
TEST(Pcapng, SecondRawIpInterfaceIsRefusedByLibpcap) {
  const Bytes raw = test::ipv4({}, test::udp(1, 2368, Bytes{7}));
  PcapngWriter one;
  one.section().interface(101, 9).packet(0, 1, raw).packet(0, 2, raw);
  test::ReadAll r = read_file(one.bytes());
  EXPECT_EQ(r.last, ReadStatus::kEnd);
  EXPECT_EQ(r.datagrams.size(), 2u);

  PcapngWriter two;
  two.section().interface(101, 9).packet(0, 1, raw).interface(101, 9).packet(1, 2, raw);
  r = read_file(two.bytes());
  EXPECT_EQ(r.last, ReadStatus::kError);
  EXPECT_EQ(r.datagrams.size(), 1u);
  EXPECT_NE(r.error.find("an interface has a type 101 different"), std::string::npos) << r.error;
}

TEST(Pcapng, InterfaceWithAnotherSnapshotLengthEndsTheRead) {
  PcapngWriter w;
  w.section()
      .interface(1, 9, 65535)
      .packet(0, 1, udp_frame(2368, 1))
      .interface(1, 9, 1500)
      .packet(1, 2, udp_frame(2368, 2));
  const test::ReadAll r = read_file(w.bytes());
  EXPECT_EQ(r.last, ReadStatus::kError);
  EXPECT_EQ(r.datagrams.size(), 1u);
  EXPECT_NE(r.error.find("snapshot length 1500 different"), std::string::npos) << r.error;
}

// libpcap reads a block's length before it knows the block is a new section header, in the old
// section's byte order, so it never gets as far as its "sections with different byte orders"
// check: the swapped length looks like an oversized block.
TEST(Pcapng, SectionInTheOtherByteOrderEndsTheRead) {
  PcapngWriter little;
  little.section().interface(1, 9).packet(0, 1, udp_frame(2368, 1));
  PcapngWriter big(true);
  big.section().interface(1, 9).packet(0, 2, udp_frame(2368, 2));
  const test::ReadAll r = read_file(test::concat({little.bytes(), big.bytes()}));
  EXPECT_EQ(r.last, ReadStatus::kError);
  EXPECT_EQ(r.datagrams.size(), 1u);
  EXPECT_NE(r.error.find(": record 1: pcapng block size"), std::string::npos) << r.error;
}

TEST(Pcapng, PacketOnUndescribedInterface) {
  PcapngWriter w;
  w.section().interface(1, 9).packet(0, 1, udp_frame(2368, 1)).packet(3, 2, udp_frame(2368, 2));
  const test::ReadAll r = read_file(w.bytes());
  EXPECT_EQ(r.last, ReadStatus::kError);
  EXPECT_EQ(r.datagrams.size(), 1u);
  EXPECT_FALSE(r.error.empty());
}

TEST(Pcapng, TruncatedFinalBlock) {
  PcapngWriter w;
  w.section().interface(1, 9).packet(0, 1, udp_frame(2368, 1)).packet(0, 2, udp_frame(2368, 2));
  const Bytes cut(w.bytes().begin(), w.bytes().end() - 20);
  const test::ReadAll r = read_file(cut);
  EXPECT_EQ(r.last, ReadStatus::kEnd) << r.error;
  EXPECT_EQ(r.datagrams.size(), 1u);
  EXPECT_EQ(r.stats.truncated_final_record, 1u);
}

// A 64-bit pcapng timestamp can name a second past 2262, which int64 nanoseconds cannot hold.
TEST(Pcapng, TimestampBeyondInt64NanosecondsIsCounted) {
  PcapngWriter w;
  w.section()
      .interface(1, 9)
      .packet(0, 0xFFFFFFFFFFFFFFFF, udp_frame(2368, 1))
      .packet(0, 9'223'372'036'854'775'807, udp_frame(2368, 2));  // INT64_MAX ns: still fine
  const test::ReadAll r = read_file(w.bytes());
  ASSERT_EQ(r.datagrams.size(), 1u);
  EXPECT_EQ(r.datagrams[0].time, INT64_MAX);
  EXPECT_EQ(r.datagrams[0].record_index, 1u);
  EXPECT_EQ(r.stats.timestamp_out_of_range, 1u);
}

}  // namespace
}  // namespace lrodom::drivers::capture
