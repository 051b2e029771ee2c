#pragma once
// Durations counted in fixed geometric buckets, 2 % wide from 1 us to 100 s, so the core thread
// can keep its per-scan times for the whole run without allocating: a quantile comes back as its
// bucket's upper edge, at most 2 % above the true value.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/common/time.hpp"

namespace lrodom::daemon {

class LatencyHistogram {
 public:
  static constexpr double kGrowth = 1.02;
  static constexpr double kFirstEdgeNs = 1000.0;  // 1 us: everything shorter is bucket 0
  static constexpr std::size_t kBuckets = 931;    // 1 us * 1.02^930 > 100 s

  void add(core::TimeNs duration) noexcept {
    ++counts_[bucket_of(duration)];
    ++total_;
  }

  std::uint64_t count() const noexcept { return total_; }

  // The q-quantile (0..1) in nanoseconds; 0 when empty.
  double quantile_ns(double q) const noexcept {
    if (total_ == 0) return 0.0;
    // The smallest bucket whose cumulative count reaches ceil(q * total), at least 1.
    const auto rank = static_cast<std::uint64_t>(
        std::max(1.0, std::ceil(q * static_cast<double>(total_))));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) {
      seen += counts_[b];
      if (seen >= rank) return upper_edge_ns(b);
    }
    return upper_edge_ns(kBuckets - 1);
  }

  static double upper_edge_ns(std::size_t bucket) noexcept {
    return kFirstEdgeNs * std::pow(kGrowth, static_cast<double>(bucket));
  }

 private:
  static std::size_t bucket_of(core::TimeNs duration) noexcept {
    const double ns = static_cast<double>(duration);
    if (!(ns > kFirstEdgeNs)) return 0;
    // Bucket b holds (edge(b-1), edge(b)].
    const auto b = static_cast<std::size_t>(std::ceil(std::log(ns / kFirstEdgeNs) / std::log(kGrowth)));
    return b < kBuckets ? b : kBuckets - 1;
  }

  std::array<std::uint64_t, kBuckets> counts_{};
  std::uint64_t total_ = 0;
};

}  // namespace lrodom::daemon
