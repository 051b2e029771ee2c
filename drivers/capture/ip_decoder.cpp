#include "drivers/capture/ip_decoder.hpp"

#include <algorithm>
#include <cstddef>

#include "core/common/byte_order.hpp"

namespace lrodom::drivers::capture {
namespace {

using core::load_be16;

constexpr std::size_t kIpv4MinHeader = 20;
constexpr std::size_t kIpv6Header = 40;
constexpr std::size_t kUdpHeader = 8;

constexpr std::uint16_t kIpv4MoreFragments = 0x2000;
constexpr std::uint16_t kIpv4OffsetMask = 0x1FFF;

constexpr std::uint8_t kIpv6HopByHop = 0;
constexpr std::uint8_t kIpv6Routing = 43;
constexpr std::uint8_t kIpv6Fragment = 44;
constexpr std::uint8_t kIpv6DestinationOptions = 60;

void copy_address(std::span<const std::uint8_t> from, IpAddress& to) {
  std::copy(from.begin(), from.end(), to.bytes.begin());
}

}  // namespace

FrameStatus decode_udp(std::span<const std::uint8_t> ip_payload, UdpDatagram& out) noexcept {
  out = UdpDatagram{};
  if (ip_payload.size() < kUdpHeader) return FrameStatus::kMalformedUdp;
  const std::size_t length = load_be16(ip_payload, 4);
  if (length < kUdpHeader || length > ip_payload.size()) return FrameStatus::kMalformedUdp;
  out.src_port = load_be16(ip_payload, 0);
  out.dst_port = load_be16(ip_payload, 2);
  out.payload = ip_payload.subspan(kUdpHeader, length - kUdpHeader);
  return FrameStatus::kUdp;
}

FrameStatus decode_ipv4(std::span<const std::uint8_t> bytes, bool record_truncated,
                        DecodedFrame& out) noexcept {
  out = DecodedFrame{};
  if (bytes.size() < kIpv4MinHeader) {
    return short_input(record_truncated, FrameStatus::kMalformedIpv4);
  }
  if ((bytes[0] >> 4) != 4) return FrameStatus::kMalformedIpv4;
  const std::size_t header_length = std::size_t{bytes[0] & 0x0Fu} * 4;  // IHL, options included
  if (header_length < kIpv4MinHeader) return FrameStatus::kMalformedIpv4;
  if (bytes.size() < header_length) {
    return short_input(record_truncated, FrameStatus::kMalformedIpv4);
  }
  const std::size_t total_length = load_be16(bytes, 2);
  if (total_length < header_length) return FrameStatus::kMalformedIpv4;

  const std::uint16_t flags_offset = load_be16(bytes, 6);
  out.ip_version = IpVersion::kV4;
  out.ipv4_id = load_be16(bytes, 4);
  out.more_fragments = (flags_offset & kIpv4MoreFragments) != 0;
  out.fragment_offset = static_cast<std::uint16_t>((flags_offset & kIpv4OffsetMask) * 8);
  out.protocol = bytes[9];
  copy_address(bytes.subspan(12, 4), out.src);
  copy_address(bytes.subspan(16, 4), out.dst);
  if (out.protocol != kIpProtocolUdp) return FrameStatus::kNotUdp;
  const bool fragment = out.more_fragments || out.fragment_offset != 0;

  if (total_length <= bytes.size()) {
    out.ip_payload = bytes.subspan(header_length, total_length - header_length);
    if (fragment) return FrameStatus::kIpv4Fragment;
    return decode_udp(out.ip_payload, out.udp);
  }
  if (record_truncated) return FrameStatus::kTruncated;
  if (fragment) return FrameStatus::kMalformedIpv4;
  // The whole frame is here but the total length overstates it; trust UDP's length if it fits.
  out.ip_payload = bytes.subspan(header_length);
  if (decode_udp(out.ip_payload, out.udp) != FrameStatus::kUdp) return FrameStatus::kMalformedIpv4;
  out.ip_length_exceeds_frame = true;
  return FrameStatus::kUdp;
}

FrameStatus decode_ipv6(std::span<const std::uint8_t> bytes, bool record_truncated,
                        DecodedFrame& out) noexcept {
  out = DecodedFrame{};
  if (bytes.size() < kIpv6Header) {
    return short_input(record_truncated, FrameStatus::kMalformedIpv6);
  }
  if ((bytes[0] >> 4) != 6) return FrameStatus::kMalformedIpv6;
  const std::size_t payload_length = load_be16(bytes, 4);
  if (payload_length == 0) return FrameStatus::kMalformedIpv6;
  if (payload_length > bytes.size() - kIpv6Header) {
    return short_input(record_truncated, FrameStatus::kMalformedIpv6);
  }
  out.ip_version = IpVersion::kV6;
  copy_address(bytes.subspan(8, 16), out.src);
  copy_address(bytes.subspan(24, 16), out.dst);

  std::uint8_t next_header = bytes[6];
  std::span<const std::uint8_t> rest = bytes.subspan(kIpv6Header, payload_length);
  // Each extension header is at least 8 bytes, so the loop ends within payload_length / 8 turns.
  for (;;) {
    out.protocol = next_header;
    switch (next_header) {
      case kIpProtocolUdp:
        out.ip_payload = rest;
        return decode_udp(rest, out.udp);
      case kIpv6HopByHop:
      case kIpv6Routing:
      case kIpv6DestinationOptions: {
        if (rest.size() < 2) return FrameStatus::kMalformedIpv6;
        const std::size_t length = (std::size_t{rest[1]} + 1) * 8;
        if (length > rest.size()) return FrameStatus::kMalformedIpv6;
        next_header = rest[0];
        rest = rest.subspan(length);
        break;
      }
      case kIpv6Fragment:
        return FrameStatus::kIpv6Fragment;
      default:
        return FrameStatus::kNotUdp;
    }
  }
}

}  // namespace lrodom::drivers::capture
