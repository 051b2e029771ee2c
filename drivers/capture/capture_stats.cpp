#include "drivers/capture/capture_stats.hpp"

namespace lrodom::drivers::capture {

void count_rejected(CaptureStats& stats, FrameStatus status) noexcept {
  switch (status) {
    case FrameStatus::kUdp:
    case FrameStatus::kIpv4Fragment:
      return;
    case FrameStatus::kUnsupportedLinkType:
      ++stats.unsupported_link_type;
      return;
    case FrameStatus::kNotIp:
      ++stats.not_ip;
      return;
    case FrameStatus::kNotUdp:
      ++stats.not_udp;
      return;
    case FrameStatus::kTruncated:
      ++stats.truncated_frames;
      return;
    case FrameStatus::kMalformedLinkLayer:
      ++stats.malformed_link_layer;
      return;
    case FrameStatus::kMalformedIpv4:
      ++stats.malformed_ipv4;
      return;
    case FrameStatus::kMalformedIpv6:
      ++stats.malformed_ipv6;
      return;
    case FrameStatus::kMalformedUdp:
      ++stats.malformed_udp;
      return;
    case FrameStatus::kIpv6Fragment:
      ++stats.ipv6_fragments_dropped;
      return;
  }
}

std::string to_string(const CaptureStats& stats) {
  std::string text;
  for_each_counter(stats, [&text](std::string_view name, std::uint64_t value) {
    if (value == 0 && name != "records" && name != "datagrams") return;
    if (!text.empty()) text += ' ';
    text += name;
    text += '=';
    text += std::to_string(value);
  });
  return text;
}

}  // namespace lrodom::drivers::capture
