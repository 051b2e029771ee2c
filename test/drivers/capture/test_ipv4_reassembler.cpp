// Ipv4Reassembler against datagrams the test splits itself, so the expected bytes are simply
// the original datagram.

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

#include "drivers/capture/ipv4_reassembler.hpp"
#include "drivers/capture/link_layer.hpp"
#include "test_bytes.hpp"

namespace lrodom::drivers::capture {
namespace {

using test::Bytes;

constexpr core::TimeNs kT0 = 1'700'000'000 * core::kNsPerSec;

// A 64-byte IP payload: a UDP header (2368 -> 2368, length 64) then bytes 0..55.
Bytes original_datagram() {
  Bytes payload(56);
  std::iota(payload.begin(), payload.end(), std::uint8_t{0});
  return test::udp(2368, 2368, payload);
}

struct Fragment {
  DecodedFrame frame;
  Bytes data;
};

// A fragment of `datagram` covering [offset, offset + length).
Fragment piece(const Bytes& datagram, std::size_t offset, std::size_t length, bool more,
               std::uint16_t id = 7) {
  Fragment f;
  f.data.assign(datagram.begin() + static_cast<std::ptrdiff_t>(offset),
                datagram.begin() + static_cast<std::ptrdiff_t>(offset + length));
  f.frame.ip_version = IpVersion::kV4;
  f.frame.src.bytes = {10, 0, 0, 1};
  f.frame.dst.bytes = {10, 0, 0, 2};
  f.frame.protocol = kIpProtocolUdp;
  f.frame.ipv4_id = id;
  f.frame.fragment_offset = static_cast<std::uint16_t>(offset);
  f.frame.more_fragments = more;
  return f;
}

// Adds with the span pointing at the fragment's own bytes (they must outlive the call only).
bool add(Ipv4Reassembler& r, Fragment& f, core::TimeNs t, std::span<const std::uint8_t>& out) {
  f.frame.ip_payload = f.data;
  return r.add(f.frame, t, out);
}

Bytes to_bytes(std::span<const std::uint8_t> s) { return {s.begin(), s.end()}; }

TEST(Ipv4Reassembler, InOrder) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r;
  auto a = piece(d, 0, 24, true), b = piece(d, 24, 24, true), c = piece(d, 48, 16, false);
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, a, kT0, out));
  EXPECT_FALSE(add(r, b, kT0 + 1, out));
  EXPECT_EQ(r.in_flight(), 1u);
  ASSERT_TRUE(add(r, c, kT0 + 2, out));
  EXPECT_EQ(to_bytes(out), d);
  EXPECT_EQ(r.in_flight(), 0u);
  EXPECT_EQ(r.stats().fragments_received, 3u);
  EXPECT_EQ(r.stats().datagrams_reassembled, 1u);
}

TEST(Ipv4Reassembler, OutOfOrderWithOddFinalLength) {
  Bytes d = original_datagram();
  d.push_back(0xF1);  // 65 bytes: the final fragment ends inside an 8-byte block
  d.push_back(0xF2);
  d.push_back(0xF3);
  Ipv4Reassembler r;
  auto a = piece(d, 0, 16, true), b = piece(d, 16, 32, true), c = piece(d, 48, 19, false);
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, c, kT0, out));
  EXPECT_FALSE(add(r, a, kT0, out));
  ASSERT_TRUE(add(r, b, kT0, out));
  EXPECT_EQ(to_bytes(out), d);
}

TEST(Ipv4Reassembler, DuplicatesAreIgnored) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r;
  auto a = piece(d, 0, 32, true), b = piece(d, 32, 32, false);
  auto a_inner = piece(d, 8, 16, true);
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, a, kT0, out));
  EXPECT_FALSE(add(r, a, kT0, out));
  EXPECT_FALSE(add(r, a_inner, kT0, out));  // a subset of held bytes, equal
  ASSERT_TRUE(add(r, b, kT0, out));
  EXPECT_EQ(to_bytes(out), d);
  EXPECT_EQ(r.stats().fragments_duplicate, 2u);
  EXPECT_EQ(r.stats().datagrams_dropped_conflict, 0u);
}

TEST(Ipv4Reassembler, EqualOverlapAddingNewBytesIsAccepted) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r;
  auto a = piece(d, 0, 32, true), b = piece(d, 16, 32, true), c = piece(d, 40, 24, false);
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, a, kT0, out));
  EXPECT_FALSE(add(r, b, kT0, out));
  ASSERT_TRUE(add(r, c, kT0, out));
  EXPECT_EQ(to_bytes(out), d);
  EXPECT_EQ(r.stats().fragments_duplicate, 0u);
}

TEST(Ipv4Reassembler, ConflictingOverlapDropsTheDatagram) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r;
  auto a = piece(d, 0, 32, true);
  auto evil = piece(d, 24, 16, true);
  evil.data[3] ^= 0xFF;  // differs at offset 27, inside the held range
  auto b = piece(d, 32, 32, false);
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, a, kT0, out));
  EXPECT_FALSE(add(r, evil, kT0, out));
  EXPECT_EQ(r.stats().datagrams_dropped_conflict, 1u);
  EXPECT_EQ(r.in_flight(), 0u);
  // The rest arrives into a fresh slot that never completes.
  EXPECT_FALSE(add(r, b, kT0, out));
  EXPECT_EQ(r.in_flight(), 1u);
}

TEST(Ipv4Reassembler, InconsistentEndsConflict) {
  const Bytes d = original_datagram();
  std::span<const std::uint8_t> out;
  {
    Ipv4Reassembler r;  // two final fragments with different ends
    auto end48 = piece(d, 40, 8, false), end64 = piece(d, 56, 8, false);
    EXPECT_FALSE(add(r, end48, kT0, out));
    EXPECT_FALSE(add(r, end64, kT0, out));
    EXPECT_EQ(r.stats().datagrams_dropped_conflict, 1u);
  }
  {
    Ipv4Reassembler r;  // data past the final fragment's end
    auto end32 = piece(d, 24, 8, false), beyond = piece(d, 32, 16, true);
    EXPECT_FALSE(add(r, end32, kT0, out));
    EXPECT_FALSE(add(r, beyond, kT0, out));
    EXPECT_EQ(r.stats().datagrams_dropped_conflict, 1u);
  }
  {
    Ipv4Reassembler r;  // a final fragment ending before data already held
    auto middle = piece(d, 32, 16, true), end24 = piece(d, 16, 8, false);
    EXPECT_FALSE(add(r, middle, kT0, out));
    EXPECT_FALSE(add(r, end24, kT0, out));
    EXPECT_EQ(r.stats().datagrams_dropped_conflict, 1u);
  }
}

TEST(Ipv4Reassembler, MissingFragmentNeverCompletes) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r;
  auto a = piece(d, 0, 24, true), c = piece(d, 48, 16, false);
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, a, kT0, out));
  EXPECT_FALSE(add(r, c, kT0, out));
  EXPECT_EQ(r.in_flight(), 1u);
  r.flush();
  EXPECT_EQ(r.in_flight(), 0u);
  EXPECT_EQ(r.stats().datagrams_dropped_incomplete, 1u);
  EXPECT_EQ(r.stats().datagrams_reassembled, 0u);
}

TEST(Ipv4Reassembler, TimeoutOnCaptureTime) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r({.max_datagrams = 4, .timeout_ns = 100 * core::kNsPerMs});
  auto a = piece(d, 0, 32, true), b = piece(d, 32, 32, false);
  std::span<const std::uint8_t> out;
  // Exactly the timeout after the first fragment is still in time.
  EXPECT_FALSE(add(r, a, kT0, out));
  ASSERT_TRUE(add(r, b, kT0 + 100 * core::kNsPerMs, out));
  EXPECT_EQ(to_bytes(out), d);
  // One nanosecond later is not.
  EXPECT_FALSE(add(r, a, kT0, out));
  EXPECT_FALSE(add(r, b, kT0 + 100 * core::kNsPerMs + 1, out));
  EXPECT_EQ(r.stats().datagrams_dropped_timeout, 1u);
  EXPECT_EQ(r.in_flight(), 1u);  // b waits in a new slot
  // Capture time going backwards expires nothing.
  auto other = piece(d, 0, 32, true, 99);
  EXPECT_FALSE(add(r, other, kT0 - 10 * core::kNsPerSec, out));
  EXPECT_EQ(r.in_flight(), 2u);
}

TEST(Ipv4Reassembler, ExpireWithoutNewFragments) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r({.max_datagrams = 4, .timeout_ns = 100 * core::kNsPerMs});
  auto a = piece(d, 0, 32, true);
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, a, kT0, out));
  r.expire(kT0 + 100 * core::kNsPerMs);
  EXPECT_EQ(r.in_flight(), 1u);
  r.expire(kT0 + 100 * core::kNsPerMs + 1);
  EXPECT_EQ(r.in_flight(), 0u);
  EXPECT_EQ(r.stats().datagrams_dropped_timeout, 1u);
}

TEST(Ipv4Reassembler, ExtremeTimesDoNotOverflow) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r;
  auto a = piece(d, 0, 32, true), b = piece(d, 32, 32, false);
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, a, INT64_MIN, out));
  EXPECT_FALSE(add(r, b, INT64_MAX, out));
  EXPECT_EQ(r.stats().datagrams_dropped_timeout, 1u);
}

TEST(Ipv4Reassembler, EvictsOldestWhenFull) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r({.max_datagrams = 2, .timeout_ns = core::kNsPerSec});
  auto first1 = piece(d, 0, 32, true, 1), first2 = piece(d, 0, 32, true, 2);
  auto first3 = piece(d, 0, 32, true, 3);
  auto last1 = piece(d, 32, 32, false, 1), last2 = piece(d, 32, 32, false, 2);
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, first1, kT0, out));
  EXPECT_FALSE(add(r, first2, kT0 + 1, out));
  EXPECT_FALSE(add(r, first3, kT0 + 2, out));  // evicts id 1
  EXPECT_EQ(r.stats().datagrams_dropped_evicted, 1u);
  EXPECT_TRUE(add(r, last2, kT0 + 3, out));
  EXPECT_EQ(to_bytes(out), d);
  EXPECT_FALSE(add(r, last1, kT0 + 4, out));  // id 1 starts over
}

TEST(Ipv4Reassembler, InterleavedDatagramsByKey) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r;
  auto a1 = piece(d, 0, 32, true), b1 = piece(d, 32, 32, false);
  auto a2 = piece(d, 0, 32, true), b2 = piece(d, 32, 32, false);
  a2.frame.src.bytes[3] = 9;  // same id, another source: another datagram
  b2.frame.src.bytes[3] = 9;
  std::span<const std::uint8_t> out;
  EXPECT_FALSE(add(r, a1, kT0, out));
  EXPECT_FALSE(add(r, a2, kT0, out));
  EXPECT_EQ(r.in_flight(), 2u);
  EXPECT_TRUE(add(r, b2, kT0, out));
  EXPECT_TRUE(add(r, b1, kT0, out));
  EXPECT_EQ(r.stats().datagrams_reassembled, 2u);
}

TEST(Ipv4Reassembler, MalformedAndTooLarge) {
  const Bytes d = original_datagram();
  Ipv4Reassembler r;
  std::span<const std::uint8_t> out;
  auto odd = piece(d, 0, 20, true);  // non-final, not a multiple of 8
  EXPECT_FALSE(add(r, odd, kT0, out));
  auto empty = piece(d, 8, 0, false);
  EXPECT_FALSE(add(r, empty, kT0, out));
  EXPECT_EQ(r.stats().fragments_malformed, 2u);

  const Bytes big(16, 0x55);
  auto start = piece(d, 0, 32, true);
  EXPECT_FALSE(add(r, start, kT0, out));
  Fragment tail = piece(big, 0, 16, false);
  tail.frame.fragment_offset = 65504;  // ends at 65520 > 65515
  EXPECT_FALSE(add(r, tail, kT0, out));
  EXPECT_EQ(r.stats().datagrams_dropped_too_large, 1u);
  EXPECT_EQ(r.in_flight(), 0u);
  // Ending exactly at the limit is fine.
  Fragment edge = piece(big, 0, 11, false);
  edge.frame.fragment_offset = 65504;
  EXPECT_FALSE(add(r, edge, kT0, out));
  EXPECT_EQ(r.in_flight(), 1u);
}

// Hand-built Ethernet frames through decode_frame, the reassembler, then decode_udp.
TEST(Ipv4Reassembler, FromWireFrames) {
  const Bytes payload = {'l', 'r', 'o', 'd', 'o', 'm', '-', 'f', 'r', 'a', 'g', 's'};
  const Bytes datagram = test::udp(40000, 2368, payload);  // 20 bytes of IP payload
  test::Ipv4Fields ip;
  ip.id = 0x0BAD;
  ip.flags_offset = 0x2000;  // MF, offset 0
  const Bytes frame1 =
      test::ethernet(0x0800, test::ipv4(ip, std::span<const std::uint8_t>(datagram).first(16)));
  ip.flags_offset = 2;  // offset 16, last
  const Bytes frame2 =
      test::ethernet(0x0800, test::ipv4(ip, std::span<const std::uint8_t>(datagram).subspan(16)));

  Ipv4Reassembler r;
  DecodedFrame f;
  std::span<const std::uint8_t> whole;
  ASSERT_EQ(decode_frame(LinkType::kEthernet, frame2, frame2.size(), f),
            FrameStatus::kIpv4Fragment);
  EXPECT_FALSE(r.add(f, kT0, whole));
  ASSERT_EQ(decode_frame(LinkType::kEthernet, frame1, frame1.size(), f),
            FrameStatus::kIpv4Fragment);
  ASSERT_TRUE(r.add(f, kT0, whole));
  UdpDatagram udp;
  ASSERT_EQ(decode_udp(whole, udp), FrameStatus::kUdp);
  EXPECT_EQ(udp.src_port, 40000);
  EXPECT_EQ(udp.dst_port, 2368);
  EXPECT_EQ(to_bytes(udp.payload), payload);
}

}  // namespace
}  // namespace lrodom::drivers::capture
