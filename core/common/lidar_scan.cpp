#include "core/common/lidar_scan.hpp"

#include <algorithm>

namespace lrodom::core {

LidarScan::LidarScan(std::size_t capacity)
    : points_(std::make_unique_for_overwrite<LidarPoint[]>(capacity)), capacity_(capacity) {}

void LidarScan::clear() noexcept {
  size_ = 0;
  sequence = 0;
  start_ns = 0;
  end_ns = 0;
  model = LidarModel::kUnknown;
  return_mode = ReturnMode::kUnknown;
  partial = false;
  counters = {};
}

std::span<LidarPoint> LidarScan::grow(std::size_t n) noexcept {
  const std::size_t granted = std::min(n, capacity_ - size_);
  counters.overflow_points += static_cast<std::uint32_t>(n - granted);
  const std::span<LidarPoint> added{points_.get() + size_, granted};
  size_ += granted;
  return added;
}

void LidarScan::copy_from(const LidarScan& other) noexcept {
  const std::size_t n = std::min(capacity_, other.size_);
  std::copy_n(other.points_.get(), n, points_.get());
  size_ = n;
  sequence = other.sequence;
  start_ns = other.start_ns;
  end_ns = other.end_ns;
  model = other.model;
  return_mode = other.return_mode;
  partial = other.partial;
  ready_host_ns = other.ready_host_ns;
  counters = other.counters;
  counters.overflow_points += static_cast<std::uint32_t>(other.size_ - n);
}

}  // namespace lrodom::core
