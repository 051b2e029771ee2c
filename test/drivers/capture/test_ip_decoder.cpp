// IPv4, IPv6 and UDP decoding through decode_frame on Ethernet frames built field by field.

#include <gtest/gtest.h>

#include <cstdint>

#include "drivers/capture/ip_decoder.hpp"
#include "drivers/capture/link_layer.hpp"
#include "test_bytes.hpp"

namespace lrodom::drivers::capture {
namespace {

using test::Bytes;

const Bytes kPayload = {0x10, 0x20, 0x30, 0x40, 0x50, 0x60};

// The spans in `out` point into `frame`, so callers keep the frame alive while they look.
FrameStatus decode_eth(const Bytes& frame, DecodedFrame& out, std::size_t wire_length = 0) {
  return decode_frame(LinkType::kEthernet, frame, wire_length ? wire_length : frame.size(), out);
}

Bytes payload_of(const DecodedFrame& f) { return {f.udp.payload.begin(), f.udp.payload.end()}; }

TEST(Ipv4, OptionsForEveryIhl) {
  for (std::uint8_t ihl = 5; ihl <= 15; ++ihl) {
    test::Ipv4Fields ip;
    ip.ihl = ihl;
    const Bytes frame = test::ethernet(0x0800, test::ipv4(ip, test::udp(1111, 2368, kPayload)));
    ASSERT_EQ(frame.size(), 14u + ihl * 4u + 8u + kPayload.size());
    DecodedFrame f;
    ASSERT_EQ(decode_eth(frame, f), FrameStatus::kUdp) << "IHL " << int{ihl};
    EXPECT_EQ(f.udp.src_port, 1111);
    EXPECT_EQ(f.udp.dst_port, 2368);
    EXPECT_EQ(payload_of(f), kPayload);
  }
}

TEST(Ipv4, BadIhlAndVersion) {
  DecodedFrame f;
  for (std::uint8_t ihl = 0; ihl < 5; ++ihl) {
    test::Ipv4Fields ip;
    ip.ihl = ihl;
    ip.total_length = 20 + 14;
    Bytes packet = test::ipv4(ip, test::udp(1, 2, kPayload));
    EXPECT_EQ(decode_eth(test::ethernet(0x0800, packet), f), FrameStatus::kMalformedIpv4);
  }
  // IHL 15 (60 bytes) in a 40-byte packet: the header cannot fit.
  Bytes short_header = test::ipv4({}, test::udp(1, 2, Bytes(12, 0)));
  short_header[0] = 0x4F;
  EXPECT_EQ(decode_eth(test::ethernet(0x0800, short_header), f), FrameStatus::kMalformedIpv4);
  const Bytes eth = test::ethernet(0x0800, short_header);
  EXPECT_EQ(decode_eth(eth, f, eth.size() + 20), FrameStatus::kTruncated);

  test::Ipv4Fields v6_in_v4;
  v6_in_v4.version = 6;
  EXPECT_EQ(decode_eth(test::ethernet(0x0800, test::ipv4(v6_in_v4, test::udp(1, 2, kPayload))), f),
            FrameStatus::kMalformedIpv4);

  test::Ipv4Fields tiny_total;
  tiny_total.total_length = 19;
  EXPECT_EQ(
      decode_eth(test::ethernet(0x0800, test::ipv4(tiny_total, test::udp(1, 2, kPayload))), f),
      FrameStatus::kMalformedIpv4);
  EXPECT_EQ(decode_eth(test::ethernet(0x0800, Bytes(19, 0x45)), f), FrameStatus::kMalformedIpv4);
}

TEST(Ipv4, NotUdp) {
  test::Ipv4Fields tcp;
  tcp.protocol = 6;
  DecodedFrame f;
  EXPECT_EQ(decode_eth(test::ethernet(0x0800, test::ipv4(tcp, Bytes(20, 0))), f),
            FrameStatus::kNotUdp);
  EXPECT_EQ(f.protocol, 6);
  tcp.flags_offset = 0x2000;  // a TCP fragment is not reassembled either
  EXPECT_EQ(decode_eth(test::ethernet(0x0800, test::ipv4(tcp, Bytes(24, 0))), f),
            FrameStatus::kNotUdp);
}

TEST(Udp, LengthField) {
  DecodedFrame f;
  // UDP length 30 in a 14-byte datagram, whole frame: malformed.
  Bytes frame = test::ethernet(0x0800, test::ipv4({}, test::udp(1, 2, kPayload, 30)));
  EXPECT_EQ(decode_eth(frame, f), FrameStatus::kMalformedUdp);
  // Below the header size.
  frame = test::ethernet(0x0800, test::ipv4({}, test::udp(1, 2, kPayload, 7)));
  EXPECT_EQ(decode_eth(frame, f), FrameStatus::kMalformedUdp);
  // Shorter than the IP payload: the rest is ignored.
  frame = test::ethernet(0x0800, test::ipv4({}, test::udp(1, 2, kPayload, 10)));
  ASSERT_EQ(decode_eth(frame, f), FrameStatus::kUdp);
  EXPECT_EQ(payload_of(f), (Bytes{0x10, 0x20}));
  // An IP payload too short for a UDP header.
  frame = test::ethernet(0x0800, test::ipv4({}, Bytes{0, 1, 0, 2}));
  EXPECT_EQ(decode_eth(frame, f), FrameStatus::kMalformedUdp);
  // Zero-length payload is a valid datagram.
  frame = test::ethernet(0x0800, test::ipv4({}, test::udp(1, 2, {})));
  ASSERT_EQ(decode_eth(frame, f), FrameStatus::kUdp);
  EXPECT_TRUE(f.udp.payload.empty());
}

TEST(Ipv4, SnapshotTruncation) {
  const Bytes whole = test::ethernet(0x0800, test::ipv4({}, test::udp(1, 2, Bytes(100, 7))));
  DecodedFrame f;
  for (std::size_t kept : {std::size_t{10}, std::size_t{20}, std::size_t{40}, std::size_t{60}}) {
    const Bytes cut(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(kept));
    EXPECT_EQ(decode_eth(cut, f, whole.size()), FrameStatus::kTruncated) << kept;
  }
  // Snapshot length cut only padding: nothing needed is missing.
  Bytes padded = whole;
  padded.resize(whole.size() + 30, 0);
  EXPECT_EQ(decode_eth(whole, f, padded.size()), FrameStatus::kUdp);
}

// The HDL-32E position-packet quirk, in miniature: IPv4 total length 1234 in a short frame.
TEST(Ipv4, TotalLengthExceedsWholeFrame) {
  test::Ipv4Fields ip;
  ip.total_length = 1234;
  const Bytes frame = test::ethernet(0x0800, test::ipv4(ip, test::udp(8308, 8308, kPayload)));
  DecodedFrame f;
  ASSERT_EQ(decode_eth(frame, f), FrameStatus::kUdp);
  EXPECT_TRUE(f.ip_length_exceeds_frame);
  EXPECT_EQ(f.udp.dst_port, 8308);
  EXPECT_EQ(payload_of(f), kPayload);

  // The same frame cut by a snapshot length: bytes are really missing.
  EXPECT_EQ(decode_eth(frame, f, frame.size() + 1), FrameStatus::kTruncated);
  EXPECT_FALSE(f.ip_length_exceeds_frame);

  // UDP's own length does not fit either: nothing to trust.
  const Bytes worse = test::ethernet(0x0800, test::ipv4(ip, test::udp(8308, 8308, kPayload, 600)));
  EXPECT_EQ(decode_eth(worse, f), FrameStatus::kMalformedIpv4);

  // A fragment gets no leniency.
  test::Ipv4Fields frag = ip;
  frag.flags_offset = 0x2000;
  const Bytes fragment = test::ethernet(0x0800, test::ipv4(frag, Bytes(16, 1)));
  EXPECT_EQ(decode_eth(fragment, f), FrameStatus::kMalformedIpv4);
}

TEST(Ipv4, Fragments) {
  test::Ipv4Fields first;
  first.id = 0xBEEF;
  first.flags_offset = 0x2000;                                 // MF, offset 0
  const Bytes data1 = test::udp(5000, 2368, Bytes(16, 0xAB));  // 24 bytes
  DecodedFrame f;
  const Bytes frame1 = test::ethernet(0x0800, test::ipv4(first, data1));
  ASSERT_EQ(decode_eth(frame1, f), FrameStatus::kIpv4Fragment);
  EXPECT_EQ(f.ipv4_id, 0xBEEF);
  EXPECT_TRUE(f.more_fragments);
  EXPECT_EQ(f.fragment_offset, 0);
  EXPECT_EQ(Bytes(f.ip_payload.begin(), f.ip_payload.end()), data1);

  test::Ipv4Fields last = first;
  last.flags_offset = 3;  // offset 3 * 8 = 24, MF clear
  const Bytes frame2 = test::ethernet(0x0800, test::ipv4(last, Bytes{9, 8, 7}));
  ASSERT_EQ(decode_eth(frame2, f), FrameStatus::kIpv4Fragment);
  EXPECT_FALSE(f.more_fragments);
  EXPECT_EQ(f.fragment_offset, 24);
  EXPECT_EQ(Bytes(f.ip_payload.begin(), f.ip_payload.end()), (Bytes{9, 8, 7}));

  test::Ipv4Fields max_offset = first;
  max_offset.flags_offset = 0x3FFF;  // MF and the largest offset
  ASSERT_EQ(decode_eth(test::ethernet(0x0800, test::ipv4(max_offset, Bytes(8, 0))), f),
            FrameStatus::kIpv4Fragment);
  EXPECT_EQ(f.fragment_offset, 8191 * 8);
}

Bytes ext_header(std::uint8_t next, std::uint8_t length_units) {
  Bytes h((length_units + 1u) * 8u, 0);
  h[0] = next;
  h[1] = length_units;
  return h;
}

TEST(Ipv6, ExtensionHeadersAndFragments) {
  const Bytes datagram = test::udp(7000, 2368, kPayload);
  DecodedFrame f;
  // Routing (43) then UDP.
  const Bytes routed = test::ipv6(43, test::concat({ext_header(17, 2), datagram}));
  const Bytes routed_frame = test::ethernet(0x86DD, routed);
  ASSERT_EQ(decode_eth(routed_frame, f), FrameStatus::kUdp);
  EXPECT_EQ(f.udp.dst_port, 2368);
  EXPECT_EQ(payload_of(f), kPayload);
  // Hop-by-hop, routing, destination options, then UDP.
  const Bytes chain = test::ipv6(
      0, test::concat({ext_header(43, 0), ext_header(60, 1), ext_header(17, 0), datagram}));
  const Bytes chain_frame = test::ethernet(0x86DD, chain, {0x8100});
  ASSERT_EQ(decode_eth(chain_frame, f), FrameStatus::kUdp);
  EXPECT_EQ(payload_of(f), kPayload);
  // Fragment header: counted and dropped.
  const Bytes fragment = test::ipv6(44, test::concat({ext_header(17, 0), datagram}));
  EXPECT_EQ(decode_eth(test::ethernet(0x86DD, fragment), f), FrameStatus::kIpv6Fragment);
  // No next header, TCP, ICMPv6.
  for (int next : {59, 6, 58}) {
    EXPECT_EQ(decode_eth(
                  test::ethernet(0x86DD, test::ipv6(static_cast<std::uint8_t>(next), datagram)), f),
              FrameStatus::kNotUdp);
  }
}

TEST(Ipv6, Malformed) {
  const Bytes datagram = test::udp(7000, 2368, kPayload);
  DecodedFrame f;
  // Extension header claims 24 bytes inside a 22-byte payload.
  EXPECT_EQ(
      decode_eth(test::ethernet(0x86DD, test::ipv6(60, test::concat({ext_header(17, 2)}), 22)), f),
      FrameStatus::kMalformedIpv6);
  // Extension header with only one byte left.
  EXPECT_EQ(decode_eth(test::ethernet(0x86DD, test::ipv6(0, Bytes{17})), f),
            FrameStatus::kMalformedIpv6);
  // Payload length past the frame: malformed when whole, truncated when cut.
  const Bytes long_claim = test::ethernet(0x86DD, test::ipv6(17, datagram, 100));
  EXPECT_EQ(decode_eth(long_claim, f), FrameStatus::kMalformedIpv6);
  EXPECT_EQ(decode_eth(long_claim, f, long_claim.size() + 86), FrameStatus::kTruncated);
  // Jumbogram marker (payload length 0).
  EXPECT_EQ(decode_eth(test::ethernet(0x86DD, test::ipv6(17, datagram, 0)), f),
            FrameStatus::kMalformedIpv6);
  // Wrong version, and a header shorter than 40 bytes.
  Bytes v4 = test::ipv6(17, datagram);
  v4[0] = 0x40;
  EXPECT_EQ(decode_eth(test::ethernet(0x86DD, v4), f), FrameStatus::kMalformedIpv6);
  EXPECT_EQ(decode_eth(test::ethernet(0x86DD, Bytes(39, 0x60)), f), FrameStatus::kMalformedIpv6);
  // UDP length past the IPv6 payload.
  EXPECT_EQ(decode_eth(test::ethernet(0x86DD, test::ipv6(17, test::udp(1, 2, kPayload, 40))), f),
            FrameStatus::kMalformedUdp);
}

}  // namespace
}  // namespace lrodom::drivers::capture
