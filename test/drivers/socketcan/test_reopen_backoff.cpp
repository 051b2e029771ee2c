#include <gtest/gtest.h>

#include <vector>

#include "drivers/io/reopen_backoff.hpp"

namespace lrodom::drivers::io {
namespace {

constexpr core::TimeNs kMs = core::kNsPerMs;

std::vector<core::TimeNs> delays(ReopenBackoff& backoff, int n) {
  std::vector<core::TimeNs> out;
  for (int i = 0; i < n; ++i) out.push_back(backoff.next_delay_ns());
  return out;
}

TEST(ReopenBackoff, DoublesFrom100MsUpTo5SecondsAndResets) {
  ReopenBackoff backoff(100 * kMs, 5000 * kMs);
  const std::vector<core::TimeNs> expected{100 * kMs,  200 * kMs,  400 * kMs,  800 * kMs,
                                           1600 * kMs, 3200 * kMs, 5000 * kMs, 5000 * kMs};
  EXPECT_EQ(delays(backoff, 8), expected);
  backoff.reset();
  EXPECT_EQ(backoff.next_delay_ns(), 100 * kMs);
  EXPECT_EQ(backoff.next_delay_ns(), 200 * kMs);
}

TEST(ReopenBackoff, BadBoundsAreMadeSafe) {
  ReopenBackoff zero(0, 0);
  EXPECT_EQ(delays(zero, 3), (std::vector<core::TimeNs>{1, 1, 1}));
  ReopenBackoff cap_below(50 * kMs, 10 * kMs);
  EXPECT_EQ(delays(cap_below, 2), (std::vector<core::TimeNs>{50 * kMs, 50 * kMs}));
  ReopenBackoff huge(INT64_MAX / 2 + 1, INT64_MAX);  // doubling must not overflow
  EXPECT_EQ(delays(huge, 2), (std::vector<core::TimeNs>{INT64_MAX / 2 + 1, INT64_MAX}));
}

}  // namespace
}  // namespace lrodom::drivers::io
