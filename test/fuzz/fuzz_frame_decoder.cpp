// Fuzzes decode_frame and, through the fragments it finds, Ipv4Reassembler and decode_udp.
//
// Input: two bytes (little-endian) choose the link type (low 15 bits, modulo the supported
// types plus one unknown) and whether records count as snapshot-truncated (top bit). The rest
// is a sequence of frames, each prefixed by its length as two little-endian bytes (a short
// final frame takes what is left), so one input can carry every fragment of a datagram.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

#include "drivers/capture/ip_decoder.hpp"
#include "drivers/capture/ipv4_reassembler.hpp"
#include "drivers/capture/link_layer.hpp"

namespace {

using lrodom::drivers::capture::LinkType;

constexpr LinkType kLinkTypes[] = {
    LinkType::kEthernet, LinkType::kRaw,       LinkType::kLinuxSll,          LinkType::kIpv4,
    LinkType::kIpv6,     LinkType::kLinuxSll2, static_cast<LinkType>(0xFFFF)};

// The decoder promises spans into its input; anything else is a bug worth a crash.
void check_inside(std::span<const std::uint8_t> inner, std::span<const std::uint8_t> outer) {
  if (inner.empty()) return;
  const std::less_equal<const std::uint8_t*> le;
  if (!le(outer.data(), inner.data()) ||
      !le(inner.data() + inner.size(), outer.data() + outer.size())) {
    __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace capture = lrodom::drivers::capture;
  // Small and short-lived so eviction and timeouts are reachable; flushed so that every input
  // starts from empty slots and a crash reproduces from its input alone.
  static capture::Ipv4Reassembler reassembler(
      {.max_datagrams = 4, .timeout_ns = 10 * lrodom::core::kNsPerMs});
  reassembler.flush();
  if (size < 2) return 0;

  const unsigned selector = data[0] | (unsigned{data[1]} << 8);
  const LinkType link_type = kLinkTypes[(selector & 0x7FFFu) % std::size(kLinkTypes)];
  const std::size_t extra_wire_bytes = (selector & 0x8000u) != 0 ? 1 : 0;

  std::span<const std::uint8_t> rest(data + 2, size - 2);
  lrodom::core::TimeNs capture_time = 0;
  while (rest.size() >= 2) {
    const std::size_t length =
        std::min<std::size_t>(rest[0] | (std::size_t{rest[1]} << 8), rest.size() - 2);
    const std::span<const std::uint8_t> frame = rest.subspan(2, length);
    rest = rest.subspan(2 + length);
    capture_time += 3 * lrodom::core::kNsPerMs;

    capture::DecodedFrame decoded;
    const capture::FrameStatus status =
        capture::decode_frame(link_type, frame, frame.size() + extra_wire_bytes, decoded);
    check_inside(decoded.ip_payload, frame);
    check_inside(decoded.udp.payload, frame);
    if (status != capture::FrameStatus::kIpv4Fragment) continue;

    std::span<const std::uint8_t> whole;
    if (!reassembler.add(decoded, capture_time, whole)) continue;
    if (whole.size() > capture::Ipv4Reassembler::kMaxPayload) __builtin_trap();
    capture::UdpDatagram udp;
    if (capture::decode_udp(whole, udp) == capture::FrameStatus::kUdp) {
      check_inside(udp.payload, whole);
    }
  }
  return 0;
}
