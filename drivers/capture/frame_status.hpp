#pragma once
// What the frame decoder made of one link-layer frame. Every value but kUdp and kIpv4Fragment is
// a reason to skip the frame, and each has its own counter in CaptureStats.

#include <cstdint>
#include <string_view>

namespace lrodom::drivers::capture {

enum class FrameStatus : std::uint8_t {
  kUdp,                  // a whole UDP datagram
  kIpv4Fragment,         // a fragment of an IPv4 UDP datagram: feed it to Ipv4Reassembler
  kUnsupportedLinkType,  // not one of the LinkType values the decoder knows
  kNotIp,                // ARP, LLDP, 802.3 LLC, raw IP with a version other than 4 or 6, ...
  kNotUdp,               // IP carrying TCP, ICMP, ESP, ...
  kTruncated,            // the capture's snapshot length cut off bytes a header or payload needs
  kMalformedLinkLayer,   // a whole frame shorter than its link-layer header and tags
  kMalformedIpv4,        // bad version or IHL, total length below the header, or too long
  kMalformedIpv6,        // bad version, payload length past the frame, broken extension header
  kMalformedUdp,         // UDP header missing, or its length below 8 or past the IP payload
  kIpv6Fragment,         // dropped: IPv6 reassembly is not implemented (see ip_decoder.hpp)
};

constexpr std::string_view to_string(FrameStatus s) {
  switch (s) {
    case FrameStatus::kUdp:
      return "udp";
    case FrameStatus::kIpv4Fragment:
      return "ipv4 fragment";
    case FrameStatus::kUnsupportedLinkType:
      return "unsupported link type";
    case FrameStatus::kNotIp:
      return "not ip";
    case FrameStatus::kNotUdp:
      return "not udp";
    case FrameStatus::kTruncated:
      return "truncated";
    case FrameStatus::kMalformedLinkLayer:
      return "malformed link layer";
    case FrameStatus::kMalformedIpv4:
      return "malformed ipv4";
    case FrameStatus::kMalformedIpv6:
      return "malformed ipv6";
    case FrameStatus::kMalformedUdp:
      return "malformed udp";
    case FrameStatus::kIpv6Fragment:
      return "ipv6 fragment";
  }
  return "unknown";
}

// Too few bytes for a header: the capture's fault when it cut the record (snapshot length),
// otherwise the packet's own.
constexpr FrameStatus short_input(bool record_truncated, FrameStatus malformed) {
  return record_truncated ? FrameStatus::kTruncated : malformed;
}

}  // namespace lrodom::drivers::capture
