#include "core/fusion/input_selector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/fusion/moving_target_confirmation.hpp"
#include "core/radar/radar_noise_model.hpp"

namespace lrodom::core {

namespace {

bool positive(double v) { return std::isfinite(v) && v > 0.0; }

const SelectorConfig& validated(const SelectorConfig& c) {
  const auto fail = [](const std::string& key, double value, const char* allowed) {
    throw std::invalid_argument("selector." + key + ": " + std::to_string(value) + " " + allowed);
  };
  if (!positive(c.degeneracy.match_distance_m)) {
    fail("match_distance_m", c.degeneracy.match_distance_m, "must be > 0");
  }
  if (!(c.degeneracy.usable_ratio >= 0.0f && c.degeneracy.usable_ratio < 1.0f)) {
    fail("usable_ratio", c.degeneracy.usable_ratio, "must be in [0, 1)");
  }
  if (!(c.degeneracy.sector_usable_ratio >= 0.0f && c.degeneracy.sector_usable_ratio < 1.0f)) {
    fail("sector_usable_ratio", c.degeneracy.sector_usable_ratio, "must be in [0, 1)");
  }
  if (!positive(c.dynamic.radius_m)) fail("dynamic_radius_m", c.dynamic.radius_m, "must be > 0");
  if (!positive(c.dynamic.gate_sq)) fail("dynamic_gate_sq", c.dynamic.gate_sq, "must be > 0");
  if (!(c.dynamic.memory_s >= 0.0f && c.dynamic.memory_s <= 10.0f)) {
    fail("dynamic.memory_s", c.dynamic.memory_s, "must be in [0, 10]");
  }
  if (!(c.dynamic.confirm_radius_m >= 0.0f) || !std::isfinite(c.dynamic.confirm_radius_m)) {
    fail("dynamic.confirm_radius_m", c.dynamic.confirm_radius_m, "must be >= 0");
  }
  if (!(c.dynamic.object_extent_sigma_m >= 0.0f) ||
      !std::isfinite(c.dynamic.object_extent_sigma_m)) {
    fail("dynamic.object_extent_sigma_m", c.dynamic.object_extent_sigma_m, "must be >= 0");
  }
  const DegeneracyConfig& d = c.degeneracy;
  if (d.match_rule != MatchRule::kNearest && d.match_rule != MatchRule::kLineOfSight) {
    fail("match_rule", static_cast<double>(d.match_rule), "must be nearest or line_of_sight");
  }
  if (d.scan_decision != ScanDecision::kPooledRatio &&
      d.scan_decision != ScanDecision::kEverySector) {
    fail("scan_decision", static_cast<double>(d.scan_decision),
         "must be pooled_ratio or every_sector");
  }
  if (!(d.line_of_sight_min_share > 0.0f && d.line_of_sight_min_share <= 1.0f)) {
    fail("line_of_sight_min_share", d.line_of_sight_min_share, "must be in (0, 1]");
  }
  if (!(d.line_of_sight_ring_window_deg >= 0.0f && d.line_of_sight_ring_window_deg <= 90.0f)) {
    fail("line_of_sight_ring_window_deg", d.line_of_sight_ring_window_deg, "must be in [0, 90]");
  }
  if (!(d.line_of_sight_azimuth_window_deg >= 0.0f &&
        d.line_of_sight_azimuth_window_deg <= 180.0f)) {
    fail("line_of_sight_azimuth_window_deg", d.line_of_sight_azimuth_window_deg,
         "must be in [0, 180]");
  }
  const LidarCoverage& cov = c.degeneracy.coverage;
  if (!(cov.min_elevation_rad + 2.0 * cov.margin_rad < cov.max_elevation_rad)) {
    fail("coverage.max_elevation", cov.max_elevation_rad,
         "must exceed min_elevation by more than twice the margin");
  }
  if (!(cov.min_range_m >= 0.0 && cov.min_range_m < cov.max_range_m)) {
    fail("coverage.max_range_m", cov.max_range_m, "must exceed min_range_m >= 0");
  }
  if (c.max_lidar_points == 0 || c.max_lidar_points > 0x7FFFFFFF) {
    fail("max_lidar_points", static_cast<double>(c.max_lidar_points), "must be in 1..2^31-1");
  }
  if (!(c.grid_cell_m >= 0.0f) || !std::isfinite(c.grid_cell_m)) {
    fail("grid_cell_m", c.grid_cell_m, "must be >= 0 (0: the query radius)");
  }
  return c;
}

PointGridConfig grid_config(const SelectorConfig& c) {
  // The larger radius: with cells at least as large as a query's radius it visits at most 3
  // cells per axis.
  const float radius = std::max(c.degeneracy.match_distance_m, c.dynamic.radius_m);
  return PointGridConfig{c.max_lidar_points, c.grid_buckets,
                         c.grid_cell_m > 0.0f ? c.grid_cell_m : radius};
}

}  // namespace

InputSelector::InputSelector(const SelectorConfig& config, const Eigen::Isometry3d& body_from_lidar,
                             const Eigen::Isometry3d& body_from_radar)
    : config_(validated(config)),
      lidar_from_body_(body_from_lidar.inverse()),
      body_from_radar_(body_from_radar),
      sectors_(config.sectors),
      detector_(config.degeneracy, config.sectors.sectors),
      filter_(config.dynamic),
      grid_(grid_config(config)),
      range_image_(config.degeneracy.range_image),
      keep_(std::make_unique<std::uint8_t[]>(config.max_lidar_points)),
      out_(config.max_lidar_points + RadarScan::kCapacity, config.max_lidar_points) {}

const FusionInput& InputSelector::select(const LidarScan& scan, const RadarScan& radar,
                                         const EgoVelocity& ego, const RadarSplit& split,
                                         const Eigen::Isometry3d& body_then_from_body_radar_time,
                                         std::span<const EarlierRadarCycle> earlier) noexcept {
  out_.clear();
  out_.start_ns = scan.start_ns;
  out_.end_ns = scan.end_ns;
  out_.radar_time_ns = radar.time_ns;
  out_.sequence = scan.sequence;
  out_.ego = ego;

  FusionStats& stats = out_.stats;
  const std::size_t n = std::min(scan.size(), config_.max_lidar_points);
  const std::span<const LidarPoint> lidar = scan.points().first(n);
  stats.lidar_points_in = static_cast<std::uint32_t>(scan.size());
  stats.lidar_over_capacity = static_cast<std::uint32_t>(scan.size() - n);
  stats.radar_targets = radar.count;
  stats.ego_valid = ego.valid();
  std::fill_n(keep_.get(), n, std::uint8_t{1});

  lidar_from_radar_ = lidar_from_body_ * body_then_from_body_radar_time * body_from_radar_;
  lidar_from_radar_r_ = lidar_from_radar_.linear().cast<float>();
  lidar_from_radar_t_ = lidar_from_radar_.translation().cast<float>();

  static_size_ = 0;
  if (stats.ego_valid) {
    stats.static_count = split.static_count;
    stats.dynamic_count = split.dynamic_count;
    stats.clutter_count = split.clutter_count;
    stats.gated_out = split.gated_out;
    transform_static(radar, split);
  }
  if (!config_.use_lidar) {
    out_.mode = FusionMode::kRadar;
    emit_radar(radar, scan.start_ns, false);
    return out_;
  }
  bool grid_built = false;  // the grid serves both rules' dynamic removal; built once at most
  if (stats.ego_valid) {
    const std::span<const StaticTarget> targets{static_targets_.data(), static_size_};
    if (config_.degeneracy.match_rule == MatchRule::kLineOfSight) {
      stats.lidar_non_finite = range_image_.build(lidar).dropped_non_finite;
      stats.degeneracy = detector_.update(targets, range_image_);
    } else {
      stats.lidar_non_finite = grid_.build(lidar, GridPlane::kXyz).dropped_non_finite;
      grid_built = true;
      stats.degeneracy = detector_.update(targets, grid_);
    }
  } else {
    stats.degeneracy = detector_.hold();
  }

  const DegeneracyResult& decision = stats.degeneracy;
  if (!decision.lidar_usable) {
    out_.mode = FusionMode::kRadar;
    emit_radar(radar, scan.start_ns, false);
    return out_;
  }
  out_.mode = FusionMode::kLidar;
  const bool hybrid = config_.mode == SelectorMode::kSector && decision.any_sector_degraded();
  if (hybrid) {
    out_.mode = FusionMode::kHybrid;
    drop_degraded_sectors(lidar);
  }
  const TimeNs scan_middle = scan.start_ns + (scan.end_ns - scan.start_ns) / 2;
  remove_dynamic(lidar, radar, ego, split, earlier, scan_middle, grid_built);
  emit_lidar(lidar);
  if (hybrid) emit_radar(radar, scan.start_ns, true);
  return out_;
}

void InputSelector::transform_static(const RadarScan& radar, const RadarSplit& split) noexcept {
  const std::size_t count = std::min<std::size_t>(split.static_count, RadarScan::kCapacity);
  for (std::size_t k = 0; k < count; ++k) {
    const std::uint16_t idx = split.static_targets[k];
    if (idx >= radar.count) continue;  // a split from another scan; nothing to point at
    const RadarPoint& p = radar.points[idx];
    StaticTarget& t = static_targets_[static_size_];
    t.lidar_position = lidar_from_radar_r_ * Eigen::Vector3f{p.x, p.y, p.z} + lidar_from_radar_t_;
    t.sector = sectors_.sector_of(p.x, p.y);
    static_radar_index_[static_size_] = idx;
    ++static_size_;
  }
}

void InputSelector::drop_degraded_sectors(std::span<const LidarPoint> lidar) noexcept {
  // Sectors are the radar's view directions at the radar's time: a LiDAR point's sector is its
  // azimuth in that radar frame, so a LiDAR point and a radar point on the same surface agree.
  const Eigen::Matrix3f r = lidar_from_radar_r_.transpose();
  const Eigen::Vector3f t = -(r * lidar_from_radar_t_);
  const DegeneracyResult& d = out_.stats.degeneracy;
  std::uint32_t dropped = 0;
  for (std::size_t i = 0; i < lidar.size(); ++i) {
    const LidarPoint& p = lidar[i];
    // Only x and y of the point in the radar frame are needed.
    const float x = r(0, 0) * p.x + r(0, 1) * p.y + r(0, 2) * p.z + t.x();
    const float y = r(1, 0) * p.x + r(1, 1) * p.y + r(1, 2) * p.z + t.y();
    const std::int32_t s = sectors_.sector_of(x, y);
    if (s >= 0 && d.sectors[static_cast<std::size_t>(s)].degraded) {
      keep_[i] = 0;
      ++dropped;
    }
  }
  out_.stats.lidar_dropped_in_sectors = dropped;
}

void InputSelector::remove_dynamic(std::span<const LidarPoint> lidar, const RadarScan& radar,
                                   const EgoVelocity& ego, const RadarSplit& split,
                                   std::span<const EarlierRadarCycle> earlier, TimeNs scan_middle,
                                   bool grid_built) noexcept {
  pooled_size_ = 0;
  FusionStats& stats = out_.stats;
  if (ego.valid()) {
    add_dynamic_targets(radar, ego, split, lidar_from_radar_, scan_middle, 0);
  }
  const auto memory_ns = static_cast<TimeNs>(1e9 * static_cast<double>(config_.dynamic.memory_s));
  for (const EarlierRadarCycle& c : earlier) {
    if (c.scan == nullptr || c.ego == nullptr || c.split == nullptr || !c.ego->valid() ||
        out_.end_ns - c.scan->time_ns > memory_ns || c.scan->time_ns >= radar.time_ns) {
      continue;
    }
    if (stats.earlier_cycles_used == kMaxEarlierCycles) {
      ++stats.earlier_cycles_ignored;
      continue;
    }
    ++stats.earlier_cycles_used;
    add_dynamic_targets(*c.scan, *c.ego, *c.split,
                        lidar_from_body_ * c.body_then_from_body_radar_time * body_from_radar_,
                        scan_middle, stats.earlier_cycles_used);
  }
  const std::span<CycleTarget> pooled{pooled_.data(), pooled_size_};
  std::size_t used = 0;
  // Confirmation needs a second cycle: with this scan's alone, its targets are used as they are.
  if (stats.earlier_cycles_used > 0 && config_.dynamic.confirm_radius_m > 0.0f) {
    used = confirm_across_cycles(pooled, config_.dynamic.confirm_radius_m, dynamic_targets_);
  } else {
    for (const CycleTarget& t : pooled) dynamic_targets_[used++] = t.target;
  }
  stats.dynamic_targets_pooled = static_cast<std::uint32_t>(pooled_size_);
  stats.dynamic_targets_used = static_cast<std::uint32_t>(used);
  if (used == 0) return;
  if (!grid_built) grid_.build(lidar, GridPlane::kXyz);
  const DynamicFilterStats s = filter_.remove({dynamic_targets_.data(), used}, grid_,
                                              {keep_.get(), lidar.size()}, out_.removed_storage());
  out_.set_removed_count(s.removed - s.removed_overflow);
  stats.points_removed = s.removed;
  stats.removal_candidates = s.candidates;
  stats.singular_dynamic_targets = s.singular_targets;
}

void InputSelector::add_dynamic_targets(const RadarScan& radar, const EgoVelocity& ego,
                                        const RadarSplit& split,
                                        const Eigen::Isometry3d& lidar_from_radar,
                                        TimeNs scan_middle, std::uint32_t cycle) noexcept {
  const Eigen::Matrix3d rotation = lidar_from_radar.linear();
  const double dt_s = 1e-9 * static_cast<double>(scan_middle - radar.time_ns);
  const std::size_t count = std::min<std::size_t>(split.dynamic_count, RadarScan::kCapacity);
  for (std::size_t k = 0; k < count && pooled_size_ < pooled_.size(); ++k) {
    const std::uint16_t idx = split.dynamic_targets[k];
    if (idx >= radar.count) continue;
    const RadarPoint& p = radar.points[idx];
    const Eigen::Vector3d position{p.x, p.y, p.z};
    const double range = position.norm();
    if (!(range > 0.0)) continue;
    // v_d = u . (v_object - v_radar), so the object's radial ground speed is v_d + u . v_radar.
    const Eigen::Vector3d u = position / range;
    const double radial_ground_speed = p.radial_speed_mps + u.dot(ego.velocity);
    const Eigen::Vector3d q = lidar_from_radar * (position + dt_s * radial_ground_speed * u);
    const Eigen::Matrix3d c =
        rotation * radar_point_covariance(p, config_.noise) * rotation.transpose();
    CycleTarget& t = pooled_[pooled_size_++];
    t.target.xy = q.head<2>().cast<float>();
    t.target.covariance = c.topLeftCorner<2, 2>().cast<float>();
    t.cycle = cycle;
  }
}

void InputSelector::emit_lidar(std::span<const LidarPoint> lidar) noexcept {
  for (std::size_t i = 0; i < lidar.size(); ++i) {
    if (keep_[i] != 0) out_.push(lidar_fusion_point(lidar[i]));
  }
}

void InputSelector::emit_radar(const RadarScan& radar, TimeNs scan_start,
                               bool degraded_sectors_only) noexcept {
  const DegeneracyResult& d = out_.stats.degeneracy;
  const TimeNs offset =
      std::clamp<TimeNs>(radar.time_ns - scan_start, std::numeric_limits<std::int32_t>::min(),
                         std::numeric_limits<std::int32_t>::max());
  FusionPoint fp;
  fp.source = PointSource::kRadar;
  fp.time_offset_ns = static_cast<std::int32_t>(offset);
  std::uint32_t added = 0;
  for (std::size_t k = 0; k < static_size_; ++k) {
    const StaticTarget& t = static_targets_[k];
    if (degraded_sectors_only &&
        (t.sector < 0 || !d.sectors[static_cast<std::size_t>(t.sector)].degraded)) {
      continue;
    }
    const RadarPoint& p = radar.points[static_radar_index_[k]];
    fp.position = t.lidar_position;
    fp.intensity = p.snr_db;
    fp.covariance = (lidar_from_radar_.linear() * radar_point_covariance(p, config_.noise) *
                     lidar_from_radar_.linear().transpose())
                        .cast<float>();
    if (out_.push(fp)) ++added;
  }
  out_.stats.radar_points_added = added;
}

}  // namespace lrodom::core
