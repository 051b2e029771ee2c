#pragma once
// Link layer: from a captured frame to the IP packet it carries. Pure functions over bytes, so
// the same code serves capture files and a live raw socket.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "drivers/capture/frame_status.hpp"
#include "drivers/capture/ip_decoder.hpp"

namespace lrodom::drivers::capture {

// LINKTYPE_* values as written in pcap and pcapng files (tcpdump.org/linktypes.html). They are
// not libpcap's DLT_* values: raw IP is LINKTYPE_RAW 101 in files but DLT_RAW 12 or 14 depending
// on the OS, so PcapUdpReader translates what pcap_datalink() returns.
enum class LinkType : std::uint32_t {
  kEthernet = 1,     // LINKTYPE_ETHERNET
  kRaw = 101,        // LINKTYPE_RAW: IPv4 or IPv6, told apart by the version nibble
  kLinuxSll = 113,   // LINKTYPE_LINUX_SLL: Linux "any" device, 16-byte cooked header
  kIpv4 = 228,       // LINKTYPE_IPV4
  kIpv6 = 229,       // LINKTYPE_IPV6
  kLinuxSll2 = 276,  // LINKTYPE_LINUX_SLL2: 20-byte cooked header with the interface index
};

inline constexpr LinkType kSupportedLinkTypes[] = {LinkType::kEthernet, LinkType::kRaw,
                                                   LinkType::kLinuxSll, LinkType::kIpv4,
                                                   LinkType::kIpv6,     LinkType::kLinuxSll2};

constexpr std::string_view to_string(LinkType t) {
  switch (t) {
    case LinkType::kEthernet:
      return "Ethernet";
    case LinkType::kRaw:
      return "raw IP";
    case LinkType::kLinuxSll:
      return "Linux cooked (SLL)";
    case LinkType::kIpv4:
      return "raw IPv4";
    case LinkType::kIpv6:
      return "raw IPv6";
    case LinkType::kLinuxSll2:
      return "Linux cooked v2 (SLL2)";
  }
  return "unsupported";
}

// Decodes one captured frame from the link layer to the UDP payload: the link-layer header,
// stacked 802.1Q (0x8100) and QinQ (0x88A8, 0x9100) tags, then IPv4 or IPv6 (ip_decoder.hpp).
// `wire_length` is the frame's length on the wire (pcap's orig len; frame.size() for a live
// socket that saw the whole frame). When frame.size() < wire_length the record was cut by the
// snapshot length, and bytes it lacks make the frame kTruncated instead of malformed.
// On kUdp, out.udp is the datagram; on kIpv4Fragment, out.ip_payload is the fragment's data.
// Spans in `out` point into `frame`. Never reads outside `frame`.
FrameStatus decode_frame(LinkType link_type, std::span<const std::uint8_t> frame,
                         std::size_t wire_length, DecodedFrame& out) noexcept;

}  // namespace lrodom::drivers::capture
