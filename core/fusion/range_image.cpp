#include "core/fusion/range_image.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace lrodom::core {

namespace {
constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;
constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;
}  // namespace

RangeImage::RangeImage(const RangeImageConfig& config) {
  if (config.ring_count == 0 || config.ring_count > kMaxLidarRings) {
    throw std::invalid_argument("range_image.ring_count: " + std::to_string(config.ring_count) +
                                " must be in 1.." + std::to_string(kMaxLidarRings));
  }
  for (std::size_t r = 0; r < config.ring_count; ++r) {
    if (!std::isfinite(config.ring_elevations_deg[r]) ||
        std::abs(config.ring_elevations_deg[r]) > 90.0f) {
      throw std::invalid_argument("range_image.ring_elevations_deg[" + std::to_string(r) +
                                  "]: " + std::to_string(config.ring_elevations_deg[r]) +
                                  " must be a finite angle in [-90, 90]");
    }
    ring_elevation_rad_[r] = config.ring_elevations_deg[r] * kDegToRad;
  }
  if (!(config.azimuth_bin_deg > 0.0f && config.azimuth_bin_deg <= 360.0f)) {
    throw std::invalid_argument("range_image.azimuth_bin_deg: " +
                                std::to_string(config.azimuth_bin_deg) + " must be in (0, 360]");
  }
  rows_ = config.ring_count;
  // A whole number of columns per turn, at most one per 0.01 deg (the azimuth's resolution);
  // the bin actually used is 360 deg / columns.
  columns_ = static_cast<std::size_t>(
      std::clamp(std::lround(360.0f / config.azimuth_bin_deg), 1L, 36000L));
  columns_per_rad_ = static_cast<float>(columns_) / kTwoPi;
  range_ = std::make_unique<float[]>(rows_ * columns_);
}

RangeImageBuildStats RangeImage::build(std::span<const LidarPoint> points) noexcept {
  std::fill_n(range_.get(), rows_ * columns_, 0.0f);
  RangeImageBuildStats stats;
  for (const LidarPoint& p : points) {
    if (p.ring >= rows_) {
      ++stats.dropped_ring;
      continue;
    }
    const float r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (!std::isfinite(r) || !(r > 0.0f)) {
      ++stats.dropped_non_finite;
      continue;
    }
    float& c = range_[p.ring * columns_ + column_of(p.azimuth_cdeg)];
    if (c == 0.0f || r < c) c = r;
    ++stats.indexed;
  }
  return stats;
}

SightCounts RangeImage::look(const Eigen::Vector3f& p, float tolerance_m, float ring_window_rad,
                             float azimuth_window_rad) const noexcept {
  SightCounts counts;
  const float horizontal = std::sqrt(p.x() * p.x() + p.y() * p.y());
  const float r = std::sqrt(horizontal * horizontal + p.z() * p.z());
  if (!std::isfinite(r) || !(r > 0.0f)) return counts;
  const float elevation = std::atan2(p.z(), horizontal);
  // Clockwise from x, as the Velodyne azimuth: y is to the left.
  const float azimuth = -std::atan2(p.y(), p.x());
  const auto lo = static_cast<long>(std::floor((azimuth - azimuth_window_rad) * columns_per_rad_));
  const auto hi = static_cast<long>(std::floor((azimuth + azimuth_window_rad) * columns_per_rad_));
  const long columns = static_cast<long>(columns_);
  const long span = std::min(hi - lo + 1, columns);  // a window past a full turn visits it once
  for (std::size_t row = 0; row < rows_; ++row) {
    if (!(std::abs(ring_elevation_rad_[row] - elevation) <= ring_window_rad)) continue;
    const float* cells = range_.get() + row * columns_;
    const SightCounts before = counts;
    for (long k = 0; k < span; ++k) {
      const long c = ((lo + k) % columns + columns) % columns;
      const float range = cells[c];
      if (range == 0.0f) {
        ++counts.empty;
      } else if (std::abs(range - r) <= tolerance_m) {
        ++counts.sees;
      } else if (range < r) {
        ++counts.blocked;
      } else {
        ++counts.beyond;
      }
    }
    const auto sees = static_cast<std::uint16_t>(counts.sees - before.sees);
    const auto counted = static_cast<std::uint16_t>(sees + counts.against() - before.against());
    // sees / counted > best_sees / best_counted, without dividing.
    if (counted > 0 && (counts.best_ring_counted == 0 ||
                        sees * counts.best_ring_counted > counts.best_ring_sees * counted)) {
      counts.best_ring_sees = sees;
      counts.best_ring_counted = counted;
    }
  }
  return counts;
}

}  // namespace lrodom::core
