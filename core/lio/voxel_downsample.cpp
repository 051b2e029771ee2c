#include "core/lio/voxel_downsample.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace lrodom::core {

namespace {

[[noreturn]] void reject(const char* field, double value, const char* allowed) {
  char text[256];
  std::snprintf(text, sizeof text, "voxel_downsample.%s: %g is %s", field, value, allowed);
  throw std::invalid_argument(text);
}

const VoxelDownsampleConfig& validated(const VoxelDownsampleConfig& c) {
  validate(c);
  return c;
}

}  // namespace

void validate(const VoxelDownsampleConfig& c) {
  if (!(std::isfinite(c.voxel_size_m) && c.voxel_size_m > 0.0f)) {
    reject("voxel_size_m", c.voxel_size_m, "not a size (finite, > 0 m)");
  }
  if (c.max_voxels < 1 || c.max_voxels > VoxelTable::kMaxCapacity) {
    reject("max_voxels", static_cast<double>(c.max_voxels), "not a capacity (1..2^30)");
  }
}

VoxelDownsampler::VoxelDownsampler(const VoxelDownsampleConfig& config)
    : config_(validated(config)),
      inv_voxel_size_(1.0f / config.voxel_size_m),
      table_(config.max_voxels),
      points_(std::make_unique<Eigen::Vector3f[]>(config.max_voxels)),
      counts_(std::make_unique<std::uint32_t[]>(config.max_voxels)) {
  // Written once, so its pages are resident from the start (see VoxelMap).
  std::fill_n(points_.get(), config_.max_voxels, Eigen::Vector3f::Zero());
}

DownsampleStats VoxelDownsampler::downsample(std::span<const LidarPoint> points) noexcept {
  DownsampleStats stats;
  table_.clear();
  size_ = 0;
  for (const LidarPoint& lp : points) {
    const Eigen::Vector3f p{lp.x, lp.y, lp.z};
    VoxelKey key;
    if (!voxel_key_of(p, inv_voxel_size_, key)) {
      ++stats.dropped_invalid;
      continue;
    }
    const VoxelTable::Inserted slot = table_.insert(key, static_cast<std::uint32_t>(size_));
    if (slot.value == VoxelTable::kNone) {
      ++stats.dropped_overflow;
      continue;
    }
    if (slot.added) {
      points_[size_] = p;
      counts_[size_] = 1;
      ++size_;
    } else {
      points_[slot.value] += p;
      ++counts_[slot.value];
    }
    ++stats.used;
  }
  for (std::size_t i = 0; i < size_; ++i) points_[i] /= static_cast<float>(counts_[i]);
  stats.output = static_cast<std::uint32_t>(size_);
  return stats;
}

}  // namespace lrodom::core
