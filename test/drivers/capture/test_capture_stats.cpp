#include <gtest/gtest.h>

#include <set>
#include <string>

#include "drivers/capture/capture_stats.hpp"

namespace lrodom::drivers::capture {
namespace {

TEST(CaptureStats, CountRejectedByReason) {
  CaptureStats s;
  count_rejected(s, FrameStatus::kUdp);
  count_rejected(s, FrameStatus::kIpv4Fragment);
  count_rejected(s, FrameStatus::kNotIp);
  count_rejected(s, FrameStatus::kNotUdp);
  count_rejected(s, FrameStatus::kTruncated);
  count_rejected(s, FrameStatus::kMalformedLinkLayer);
  count_rejected(s, FrameStatus::kMalformedIpv4);
  count_rejected(s, FrameStatus::kMalformedIpv6);
  count_rejected(s, FrameStatus::kMalformedUdp);
  count_rejected(s, FrameStatus::kUnsupportedLinkType);
  count_rejected(s, FrameStatus::kIpv6Fragment);
  count_rejected(s, FrameStatus::kIpv6Fragment);
  EXPECT_EQ(s.not_ip, 1u);
  EXPECT_EQ(s.not_udp, 1u);
  EXPECT_EQ(s.truncated_frames, 1u);
  EXPECT_EQ(s.malformed_link_layer, 1u);
  EXPECT_EQ(s.malformed_ipv4, 1u);
  EXPECT_EQ(s.malformed_ipv6, 1u);
  EXPECT_EQ(s.malformed_udp, 1u);
  EXPECT_EQ(s.unsupported_link_type, 1u);
  EXPECT_EQ(s.ipv6_fragments_dropped, 2u);
  EXPECT_EQ(s.datagrams, 0u);
}

TEST(CaptureStats, EveryCounterHasAUniqueName) {
  CaptureStats s;
  std::set<std::string> names;
  std::size_t visits = 0;
  for_each_counter(s, [&](std::string_view name, std::uint64_t) {
    names.emplace(name);
    ++visits;
  });
  EXPECT_EQ(visits, names.size());
  // Every member is a uint64 counter, so the struct's size says how many there are.
  EXPECT_EQ(visits * sizeof(std::uint64_t), sizeof(CaptureStats));
}

TEST(CaptureStats, ToStringShowsNonZeroCounters) {
  CaptureStats s;
  EXPECT_EQ(to_string(s), "records=0 datagrams=0");
  s.records = 100;
  s.datagrams = 84;
  s.filtered_by_port = 16;
  s.reassembly.datagrams_dropped_timeout = 2;
  EXPECT_EQ(to_string(s),
            "records=100 datagrams=84 filtered_by_port=16 datagrams_dropped_timeout=2");
}

}  // namespace
}  // namespace lrodom::drivers::capture
