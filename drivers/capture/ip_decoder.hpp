#pragma once
// Network and transport layers: an IPv4 or IPv6 packet to a UDP datagram. Pure functions over
// bytes; every span they hand out points into the input.
//
// Policies, each chosen for captures of sensor traffic:
// - Checksums (IPv4 header, UDP) are not verified. Captures taken on the sending host, or on a
//   NIC with checksum offload, hold checksums the hardware fills in later, so a captured checksum
//   is unreliable evidence; the sensor payload has its own consistency checks.
// - IPv4 total length longer than the frame: some sensors get it wrong (an HDL-32E copies its
//   data packets' 1234 into its 554-byte position packets). If the record holds every byte that
//   was on the wire and the UDP datagram, as its own length field says, fits in the bytes
//   present, it is accepted with ip_length_exceeds_frame set (counted as an anomaly). If the
//   record was snapshot-truncated the bytes are really missing: kTruncated. A fragment gets no
//   such leniency (nothing inside it can be cross-checked): kMalformedIpv4.
// - Bytes after the IP total length (Ethernet padding, a trailing FCS) and after the UDP length
//   are ignored.
// - IPv6: hop-by-hop (0), routing (43) and destination options (60) headers are skipped, in any
//   order. Fragments (44) are kIpv6Fragment and dropped: IPv6 sensors keep datagrams under the
//   path MTU in practice, and reassembly would double the state to keep; the count makes a
//   capture that needs it obvious. Jumbograms (payload length 0) are kMalformedIpv6.

#include <array>
#include <cstdint>
#include <span>

#include "drivers/capture/frame_status.hpp"

namespace lrodom::drivers::capture {

inline constexpr std::uint8_t kIpProtocolUdp = 17;

enum class IpVersion : std::uint8_t { kNone = 0, kV4 = 4, kV6 = 6 };

// An IPv4 address occupies bytes 0..3, the rest stay zero; an IPv6 address uses all 16.
struct IpAddress {
  std::array<std::uint8_t, 16> bytes{};
  friend bool operator==(const IpAddress&, const IpAddress&) = default;
};

struct UdpDatagram {
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  std::span<const std::uint8_t> payload;  // after the 8-byte header, as long as its length says
};

struct DecodedFrame {
  IpVersion ip_version = IpVersion::kNone;
  IpAddress src;
  IpAddress dst;
  std::uint8_t protocol = 0;  // IPv4 protocol, or IPv6's last next-header value
  // IPv4 fragmentation fields; zero / false for IPv6 and for unfragmented datagrams.
  std::uint16_t ipv4_id = 0;
  std::uint16_t fragment_offset = 0;  // in bytes (the header field times 8)
  bool more_fragments = false;
  // Set when an unfragmented IPv4 datagram was accepted although its total length field claims
  // more bytes than the frame has (see the policy above).
  bool ip_length_exceeds_frame = false;
  std::span<const std::uint8_t> ip_payload;  // the bytes after the IP header(s)
  UdpDatagram udp;                           // valid when the status is kUdp
};

// Decode an IPv4 / IPv6 packet that starts at bytes[0] and runs to the end of the captured
// frame. record_truncated: the capture kept fewer bytes than were on the wire (see
// decode_frame). Resets `out` first, so no field carries over from an earlier frame.
FrameStatus decode_ipv4(std::span<const std::uint8_t> bytes, bool record_truncated,
                        DecodedFrame& out) noexcept;
FrameStatus decode_ipv6(std::span<const std::uint8_t> bytes, bool record_truncated,
                        DecodedFrame& out) noexcept;

// Decode the UDP header at the start of a complete IP payload (a whole datagram's, or one that
// Ipv4Reassembler put together). Returns kUdp or kMalformedUdp.
FrameStatus decode_udp(std::span<const std::uint8_t> ip_payload, UdpDatagram& out) noexcept;

}  // namespace lrodom::drivers::capture
