#include "core/fusion/degeneracy_detector.hpp"

#include <algorithm>
#include <cmath>

namespace lrodom::core {

DegeneracyDetector::DegeneracyDetector(const DegeneracyConfig& config,
                                       std::size_t sector_count) noexcept
    : config_(config),
      min_elevation_(config.coverage.min_elevation_rad + config.coverage.margin_rad),
      max_elevation_(config.coverage.max_elevation_rad - config.coverage.margin_rad) {
  result_.sector_count = static_cast<std::uint8_t>(std::min(sector_count, kMaxRadarSectors));
}

void DegeneracyDetector::reset() noexcept {
  const std::uint8_t sectors = result_.sector_count;
  result_ = DegeneracyResult{};
  result_.sector_count = sectors;
  scan_streak_ = 0;
  sector_streak_.fill(0);
}

bool DegeneracyDetector::in_coverage(const Eigen::Vector3f& p) const noexcept {
  const double x = p.x();
  const double y = p.y();
  const double z = p.z();
  const double horizontal = std::sqrt(x * x + y * y);
  const double range = std::sqrt(horizontal * horizontal + z * z);
  if (!(range >= config_.coverage.min_range_m) || !(range <= config_.coverage.max_range_m)) {
    return false;
  }
  const double elevation = std::atan2(z, horizontal);
  return elevation >= min_elevation_ && elevation <= max_elevation_;
}

bool DegeneracyDetector::apply(bool current, bool raw, std::uint16_t& streak) const noexcept {
  if (raw == current) {
    streak = 0;
    return current;
  }
  ++streak;
  if (streak >= std::max<std::uint16_t>(config_.hysteresis_scans, 1)) {
    streak = 0;
    return raw;
  }
  return current;
}

const DegeneracyResult& DegeneracyDetector::hold() noexcept {
  result_.static_points = 0;
  result_.considered = 0;
  result_.matched = 0;
  result_.ratio = 0.0f;
  result_.decided = false;
  result_.switched = false;
  for (std::uint8_t s = 0; s < result_.sector_count; ++s) {
    SectorMatch& m = result_.sectors[s];
    m.considered = m.matched = 0;
    m.ratio = 0.0f;
    m.decided = false;
  }
  return result_;
}

const DegeneracyResult& DegeneracyDetector::update(std::span<const StaticTarget> targets,
                                                   const PointGrid& lidar_grid) noexcept {
  hold();
  result_.static_points = static_cast<std::uint16_t>(std::min<std::size_t>(targets.size(), 0xFFFF));
  GridNeighbour nearest;
  for (const StaticTarget& t : targets) {
    if (!in_coverage(t.lidar_position)) continue;
    const bool matched =
        lidar_grid.nearest_within(t.lidar_position, config_.match_distance_m, nearest);
    ++result_.considered;
    result_.matched = static_cast<std::uint16_t>(result_.matched + (matched ? 1 : 0));
    if (t.sector >= 0 && t.sector < result_.sector_count) {
      SectorMatch& m = result_.sectors[static_cast<std::size_t>(t.sector)];
      ++m.considered;
      m.matched = static_cast<std::uint16_t>(m.matched + (matched ? 1 : 0));
    }
  }

  const auto ratio = [](std::uint16_t matched, std::uint16_t considered) {
    return considered == 0 ? 0.0f : static_cast<float>(matched) / static_cast<float>(considered);
  };
  result_.ratio = ratio(result_.matched, result_.considered);
  result_.decided = result_.considered >= config_.min_static_points;
  if (result_.decided) {
    const bool before = result_.lidar_usable;
    result_.lidar_usable = apply(before, result_.ratio > config_.usable_ratio, scan_streak_);
    result_.switched = before != result_.lidar_usable;
  }
  for (std::uint8_t s = 0; s < result_.sector_count; ++s) {
    SectorMatch& m = result_.sectors[s];
    m.ratio = ratio(m.matched, m.considered);
    m.decided = m.considered >= config_.min_sector_points && m.considered > 0;
    if (m.decided) {
      m.degraded = apply(m.degraded, !(m.ratio > config_.usable_ratio), sector_streak_[s]);
    }
  }
  return result_;
}

}  // namespace lrodom::core
