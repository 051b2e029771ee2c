#include "core/fusion/degeneracy_detector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lrodom::core {

DegeneracyDetector::DegeneracyDetector(const DegeneracyConfig& config,
                                       std::size_t sector_count) noexcept
    : config_(config),
      min_elevation_(config.coverage.min_elevation_rad + config.coverage.margin_rad),
      max_elevation_(config.coverage.max_elevation_rad - config.coverage.margin_rad),
      ring_window_rad_(config.line_of_sight_ring_window_deg * std::numbers::pi_v<float> / 180.0f),
      azimuth_window_rad_(config.line_of_sight_azimuth_window_deg * std::numbers::pi_v<float> /
                          180.0f) {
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
  result_.looked_past = 0;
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

void DegeneracyDetector::tally(const StaticTarget& t, bool matched) noexcept {
  ++result_.considered;
  result_.matched = static_cast<std::uint16_t>(result_.matched + (matched ? 1 : 0));
  if (t.sector >= 0 && t.sector < result_.sector_count) {
    SectorMatch& m = result_.sectors[static_cast<std::size_t>(t.sector)];
    ++m.considered;
    m.matched = static_cast<std::uint16_t>(m.matched + (matched ? 1 : 0));
  }
}

const DegeneracyResult& DegeneracyDetector::update(std::span<const StaticTarget> targets,
                                                   const PointGrid& lidar_grid) noexcept {
  hold();
  result_.static_points = static_cast<std::uint16_t>(std::min<std::size_t>(targets.size(), 0xFFFF));
  GridNeighbour nearest;
  for (const StaticTarget& t : targets) {
    if (!in_coverage(t.lidar_position)) continue;
    tally(t, lidar_grid.nearest_within(t.lidar_position, config_.match_distance_m, nearest));
  }
  return decide();
}

const DegeneracyResult& DegeneracyDetector::update(std::span<const StaticTarget> targets,
                                                   const RangeImage& lidar_image) noexcept {
  hold();
  result_.static_points = static_cast<std::uint16_t>(std::min<std::size_t>(targets.size(), 0xFFFF));
  for (const StaticTarget& t : targets) {
    if (!in_coverage(t.lidar_position)) continue;
    const SightCounts c = lidar_image.look(t.lidar_position, config_.match_distance_m,
                                           ring_window_rad_, azimuth_window_rad_);
    const unsigned counted = c.sees + c.against();
    if (counted == 0) {
      // No ring in the window (nothing to say), or every cell looked past the point.
      if (c.beyond > 0) ++result_.looked_past;
      continue;
    }
    const bool matched =
        c.sees > 0 &&
        static_cast<float>(c.sees) >= config_.line_of_sight_min_share * static_cast<float>(counted);
    tally(t, matched);
  }
  return decide();
}

const DegeneracyResult& DegeneracyDetector::decide() noexcept {
  const auto ratio = [](std::uint16_t matched, std::uint16_t considered) {
    return considered == 0 ? 0.0f : static_cast<float>(matched) / static_cast<float>(considered);
  };
  // Sectors first: kEverySector reads their raw verdicts of this scan.
  std::uint8_t decided_sectors = 0;
  std::uint8_t degraded_sectors = 0;
  for (std::uint8_t s = 0; s < result_.sector_count; ++s) {
    SectorMatch& m = result_.sectors[s];
    m.ratio = ratio(m.matched, m.considered);
    m.decided = m.considered >= config_.min_sector_points && m.considered > 0;
    if (m.decided) {
      const bool raw_degraded = !(m.ratio > config_.usable_ratio);
      ++decided_sectors;
      degraded_sectors = static_cast<std::uint8_t>(degraded_sectors + (raw_degraded ? 1 : 0));
      m.degraded = apply(m.degraded, !(m.ratio > config_.sector_usable_ratio), sector_streak_[s]);
    }
  }
  result_.ratio = ratio(result_.matched, result_.considered);
  bool raw_usable = result_.ratio > config_.usable_ratio;
  if (config_.scan_decision == ScanDecision::kEverySector) {
    result_.decided = decided_sectors >= std::max<std::uint8_t>(config_.min_decided_sectors, 1);
    raw_usable = degraded_sectors < decided_sectors;
  } else {
    result_.decided = result_.considered >= config_.min_static_points;
  }
  if (result_.decided) {
    const bool before = result_.lidar_usable;
    result_.lidar_usable = apply(before, raw_usable, scan_streak_);
    result_.switched = before != result_.lidar_usable;
  }
  return result_;
}

}  // namespace lrodom::core
