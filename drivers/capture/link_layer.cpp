#include "drivers/capture/link_layer.hpp"

#include "core/common/byte_order.hpp"

namespace lrodom::drivers::capture {
namespace {

using core::load_be16;

constexpr std::size_t kEthernetHeader = 14;  // destination, source, EtherType
constexpr std::size_t kSllHeader = 16;       // protocol (EtherType) in the last 2 bytes
constexpr std::size_t kSll2Header = 20;      // protocol (EtherType) in the first 2 bytes
constexpr std::size_t kVlanTag = 4;          // TCI, then the inner EtherType

constexpr std::uint16_t kEtherTypeIpv4 = 0x0800;
constexpr std::uint16_t kEtherTypeIpv6 = 0x86DD;
constexpr std::uint16_t kEtherTypeVlan = 0x8100;        // 802.1Q customer tag
constexpr std::uint16_t kEtherTypeQinQ = 0x88A8;        // 802.1ad service tag
constexpr std::uint16_t kEtherTypeQinQLegacy = 0x9100;  // pre-standard QinQ

bool is_vlan_tag(std::uint16_t ether_type) {
  return ether_type == kEtherTypeVlan || ether_type == kEtherTypeQinQ ||
         ether_type == kEtherTypeQinQLegacy;
}

// `type_at` is where the header's EtherType sits, `header` where the header ends. Tags follow
// the header; any number may be stacked, each consuming 4 bytes, so the loop is bounded.
FrameStatus decode_after_ether_type(std::span<const std::uint8_t> frame, std::size_t type_at,
                                    std::size_t header, bool record_truncated, DecodedFrame& out) {
  if (frame.size() < header) return short_input(record_truncated, FrameStatus::kMalformedLinkLayer);
  std::uint16_t ether_type = load_be16(frame, type_at);
  std::size_t at = header;
  while (is_vlan_tag(ether_type)) {
    if (frame.size() - at < kVlanTag) return short_input(record_truncated, FrameStatus::kMalformedLinkLayer);
    ether_type = load_be16(frame, at + 2);
    at += kVlanTag;
  }
  const std::span<const std::uint8_t> packet = frame.subspan(at);
  switch (ether_type) {
    case kEtherTypeIpv4:
      return decode_ipv4(packet, record_truncated, out);
    case kEtherTypeIpv6:
      return decode_ipv6(packet, record_truncated, out);
    default:
      return FrameStatus::kNotIp;
  }
}

FrameStatus decode_raw_ip(std::span<const std::uint8_t> frame, bool record_truncated,
                          DecodedFrame& out) {
  if (frame.empty()) return short_input(record_truncated, FrameStatus::kMalformedLinkLayer);
  switch (frame[0] >> 4) {
    case 4:
      return decode_ipv4(frame, record_truncated, out);
    case 6:
      return decode_ipv6(frame, record_truncated, out);
    default:
      return FrameStatus::kNotIp;
  }
}

}  // namespace

FrameStatus decode_frame(LinkType link_type, std::span<const std::uint8_t> frame,
                         std::size_t wire_length, DecodedFrame& out) noexcept {
  out = DecodedFrame{};
  const bool truncated = frame.size() < wire_length;
  switch (link_type) {
    case LinkType::kEthernet:
      return decode_after_ether_type(frame, 12, kEthernetHeader, truncated, out);
    case LinkType::kLinuxSll:
      return decode_after_ether_type(frame, 14, kSllHeader, truncated, out);
    case LinkType::kLinuxSll2:
      return decode_after_ether_type(frame, 0, kSll2Header, truncated, out);
    case LinkType::kRaw:
      return decode_raw_ip(frame, truncated, out);
    case LinkType::kIpv4:
      return decode_ipv4(frame, truncated, out);
    case LinkType::kIpv6:
      return decode_ipv6(frame, truncated, out);
  }
  return FrameStatus::kUnsupportedLinkType;
}

}  // namespace lrodom::drivers::capture
