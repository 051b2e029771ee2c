// decode_frame over the link layers: each golden frame is written out byte by byte, with the
// fields named, so the expected values do not depend on the decoder.

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "drivers/capture/link_layer.hpp"
#include "test_bytes.hpp"

namespace lrodom::drivers::capture {
namespace {

using test::Bytes;

// IPv4 192.168.1.201 -> 255.255.255.255, UDP 2368 -> 2368, payload DE AD BE EF.
const Bytes kIpv4UdpPacket = {
    0x45, 0x00, 0x00, 0x20,  // version 4, IHL 5, TOS, total length 32
    0x12, 0x34, 0x40, 0x00,  // id 0x1234, DF, offset 0
    0x40, 0x11, 0x00, 0x00,  // TTL 64, protocol UDP, checksum (not verified)
    0xC0, 0xA8, 0x01, 0xC9,  // 192.168.1.201
    0xFF, 0xFF, 0xFF, 0xFF,  // 255.255.255.255
    0x09, 0x40, 0x09, 0x40,  // UDP ports 2368 -> 2368
    0x00, 0x0C, 0x00, 0x00,  // UDP length 12, checksum
    0xDE, 0xAD, 0xBE, 0xEF,  // payload
};

void expect_golden_udp(FrameStatus status, const DecodedFrame& f) {
  ASSERT_EQ(status, FrameStatus::kUdp) << to_string(status);
  EXPECT_EQ(f.ip_version, IpVersion::kV4);
  EXPECT_EQ(f.src.bytes[0], 192);
  EXPECT_EQ(f.src.bytes[3], 201);
  EXPECT_EQ(f.dst.bytes[0], 255);
  EXPECT_EQ(f.dst.bytes[4], 0);  // IPv4 uses bytes 0..3 only
  EXPECT_EQ(f.protocol, 17);
  EXPECT_EQ(f.ipv4_id, 0x1234);
  EXPECT_FALSE(f.more_fragments);
  EXPECT_FALSE(f.ip_length_exceeds_frame);
  EXPECT_EQ(f.udp.src_port, 2368);
  EXPECT_EQ(f.udp.dst_port, 2368);
  EXPECT_EQ(Bytes(f.udp.payload.begin(), f.udp.payload.end()), (Bytes{0xDE, 0xAD, 0xBE, 0xEF}));
}

FrameStatus decode(LinkType t, const Bytes& frame, DecodedFrame& out) {
  return decode_frame(t, frame, frame.size(), out);
}

TEST(LinkLayer, EthernetGolden) {
  Bytes frame = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,  // destination
                 0x60, 0x76, 0x88, 0x00, 0x00, 0x01,  // source
                 0x08, 0x00};                         // EtherType IPv4
  frame.insert(frame.end(), kIpv4UdpPacket.begin(), kIpv4UdpPacket.end());
  DecodedFrame f;
  expect_golden_udp(decode(LinkType::kEthernet, frame, f), f);
}

TEST(LinkLayer, EthernetPaddingAfterTotalLengthIsIgnored) {
  Bytes frame = test::ethernet(0x0800, kIpv4UdpPacket);
  frame.resize(60 + 4, 0xAA);  // minimum frame padding, then an FCS
  DecodedFrame f;
  expect_golden_udp(decode(LinkType::kEthernet, frame, f), f);
}

TEST(LinkLayer, LinuxSllGolden) {
  Bytes frame = {0x00, 0x00,                          // packet type: to us
                 0x00, 0x01,                          // ARPHRD_ETHER
                 0x00, 0x06,                          // address length
                 0x60, 0x76, 0x88, 0x00, 0x00, 0x01,  // address
                 0x00, 0x00,                          // address padding
                 0x08, 0x00};                         // protocol IPv4
  frame.insert(frame.end(), kIpv4UdpPacket.begin(), kIpv4UdpPacket.end());
  DecodedFrame f;
  expect_golden_udp(decode(LinkType::kLinuxSll, frame, f), f);
}

TEST(LinkLayer, LinuxSll2Golden) {
  Bytes frame = {0x08, 0x00,                          // protocol IPv4
                 0x00, 0x00,                          // reserved
                 0x00, 0x00, 0x00, 0x02,              // interface index
                 0x00, 0x01,                          // ARPHRD_ETHER
                 0x00,                                // packet type
                 0x06,                                // address length
                 0x60, 0x76, 0x88, 0x00, 0x00, 0x01,  // address
                 0x00, 0x00};                         // padding
  frame.insert(frame.end(), kIpv4UdpPacket.begin(), kIpv4UdpPacket.end());
  DecodedFrame f;
  expect_golden_udp(decode(LinkType::kLinuxSll2, frame, f), f);
}

TEST(LinkLayer, RawAndIpv4LinkTypes) {
  DecodedFrame f;
  expect_golden_udp(decode(LinkType::kRaw, kIpv4UdpPacket, f), f);
  expect_golden_udp(decode(LinkType::kIpv4, kIpv4UdpPacket, f), f);
  // LINKTYPE_IPV6 promises IPv6; an IPv4 header there is a bad IPv6 version.
  EXPECT_EQ(decode(LinkType::kIpv6, kIpv4UdpPacket, f), FrameStatus::kMalformedIpv6);
}

TEST(LinkLayer, RawIpv6WithExtensionHeaders) {
  // fd00::1 -> fd00::2, hop-by-hop (8 bytes, PadN), destination options (16 bytes), UDP.
  const Bytes packet = {
      0x60, 0x00, 0x00, 0x00,                          // version 6, traffic class, flow label
      0x00, 0x24, 0x00, 0x40,                          // payload length 36, hop-by-hop, hop limit
      0xFD, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // source fd00::1
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x01,  //
      0xFD, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  // destination fd00::2
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x02,  //
      0x3C, 0x00, 0x01, 0x04, 0x00, 0x00, 0x00, 0x00,  // hop-by-hop: next 60, 8 bytes, PadN(4)
      0x11, 0x01, 0x01, 0x0C, 0x00, 0x00, 0x00, 0x00,  // dest options: next UDP, 16 bytes,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,  //   PadN(12)
      0x20, 0xB4, 0x20, 0x74, 0x00, 0x0C, 0x00, 0x00,  // UDP 8372 -> 8308, length 12
      0x01, 0x02, 0x03, 0x04,                          // payload
  };
  for (LinkType t : {LinkType::kRaw, LinkType::kIpv6}) {
    DecodedFrame f;
    ASSERT_EQ(decode(t, packet, f), FrameStatus::kUdp);
    EXPECT_EQ(f.ip_version, IpVersion::kV6);
    EXPECT_EQ(f.src.bytes[0], 0xFD);
    EXPECT_EQ(f.src.bytes[15], 0x01);
    EXPECT_EQ(f.dst.bytes[15], 0x02);
    EXPECT_EQ(f.protocol, 17);
    EXPECT_EQ(f.udp.src_port, 8372);
    EXPECT_EQ(f.udp.dst_port, 8308);
    EXPECT_EQ(Bytes(f.udp.payload.begin(), f.udp.payload.end()), (Bytes{1, 2, 3, 4}));
  }
}

TEST(LinkLayer, RawWithUnknownVersionIsNotIp) {
  Bytes packet = kIpv4UdpPacket;
  packet[0] = 0x55;
  DecodedFrame f;
  EXPECT_EQ(decode(LinkType::kRaw, packet, f), FrameStatus::kNotIp);
  EXPECT_EQ(decode(LinkType::kIpv4, packet, f), FrameStatus::kMalformedIpv4);
}

TEST(LinkLayer, VlanAndQinQTags) {
  const Bytes vlan = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x60, 0x76,
                      0x88, 0x00, 0x00, 0x01, 0x81, 0x00, 0x00, 0x64,  // 802.1Q, VLAN 100
                      0x08, 0x00};                                     // inner EtherType IPv4
  DecodedFrame f;
  expect_golden_udp(decode(LinkType::kEthernet, test::concat({vlan, kIpv4UdpPacket}), f), f);

  for (std::uint16_t outer : {std::uint16_t{0x88A8}, std::uint16_t{0x9100}}) {
    const Bytes frame = test::ethernet(0x0800, kIpv4UdpPacket, {outer, 0x8100});
    ASSERT_EQ(frame.size(), 14 + 8 + kIpv4UdpPacket.size());
    expect_golden_udp(decode(LinkType::kEthernet, frame, f), f);
  }
  const Bytes triple = test::ethernet(0x0800, kIpv4UdpPacket, {0x88A8, 0x9100, 0x8100});
  expect_golden_udp(decode(LinkType::kEthernet, triple, f), f);

  // A tag after the Linux cooked header (SLL2 protocol field first).
  const Bytes sll2_header = {0x81, 0x00,                          // protocol: 802.1Q tag follows
                             0x00, 0x00,                          // reserved
                             0x00, 0x00, 0x00, 0x01,              // interface index
                             0x00, 0x01,                          // ARPHRD_ETHER
                             0x00, 0x06,                          // packet type, address length
                             1,    2,    3,    4,    5, 6, 0, 0,  // address, padding
                             0x00, 0x64, 0x08, 0x00};             // TCI, inner EtherType IPv4
  const Bytes sll2_vlan = test::concat({sll2_header, kIpv4UdpPacket});
  expect_golden_udp(decode(LinkType::kLinuxSll2, sll2_vlan, f), f);
}

TEST(LinkLayer, TagWithoutRoomForItsEtherType) {
  const Bytes frame = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x60, 0x76, 0x88,
                       0x00, 0x00, 0x01, 0x81, 0x00, 0x00, 0x64, 0x08};
  DecodedFrame f;
  EXPECT_EQ(decode(LinkType::kEthernet, frame, f), FrameStatus::kMalformedLinkLayer);
  EXPECT_EQ(decode_frame(LinkType::kEthernet, frame, frame.size() + 40, f),
            FrameStatus::kTruncated);
}

TEST(LinkLayer, NonIpEtherTypes) {
  DecodedFrame f;
  const Bytes arp(28, 0);
  EXPECT_EQ(decode(LinkType::kEthernet, test::ethernet(0x0806, arp), f), FrameStatus::kNotIp);
  // An 802.3 frame: the type field is a length (< 0x0600), LLC follows.
  EXPECT_EQ(decode(LinkType::kEthernet, test::ethernet(0x0026, Bytes(38, 0x42)), f),
            FrameStatus::kNotIp);
  EXPECT_EQ(decode(LinkType::kEthernet, test::ethernet(0x88CC, arp, {0x8100}), f),
            FrameStatus::kNotIp);
}

TEST(LinkLayer, ShortFramesPerLinkType) {
  DecodedFrame f;
  const Bytes nine(9, 0x08);
  for (LinkType t : {LinkType::kEthernet, LinkType::kLinuxSll, LinkType::kLinuxSll2}) {
    EXPECT_EQ(decode(t, nine, f), FrameStatus::kMalformedLinkLayer) << to_string(t);
    EXPECT_EQ(decode_frame(t, nine, 100, f), FrameStatus::kTruncated) << to_string(t);
    EXPECT_EQ(decode(t, Bytes{}, f), FrameStatus::kMalformedLinkLayer) << to_string(t);
  }
  EXPECT_EQ(decode(LinkType::kRaw, Bytes{}, f), FrameStatus::kMalformedLinkLayer);
  EXPECT_EQ(decode(LinkType::kIpv4, Bytes{}, f), FrameStatus::kMalformedIpv4);
  EXPECT_EQ(decode(LinkType::kIpv6, Bytes{}, f), FrameStatus::kMalformedIpv6);
}

TEST(LinkLayer, UnsupportedLinkType) {
  DecodedFrame f;
  f.protocol = 99;  // decode_frame must reset what an earlier frame left
  EXPECT_EQ(decode(static_cast<LinkType>(105), test::ethernet(0x0800, kIpv4UdpPacket), f),
            FrameStatus::kUnsupportedLinkType);
  EXPECT_EQ(f.protocol, 0);
  EXPECT_EQ(to_string(static_cast<LinkType>(0)), "unsupported");
}

}  // namespace
}  // namespace lrodom::drivers::capture
