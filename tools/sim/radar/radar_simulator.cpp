#include "tools/sim/radar/radar_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "tools/sim/radar/radar_frames.hpp"
#include "tools/sim/radar/target_selection.hpp"

namespace lrodom::sim {

namespace {

// RCS of the candidates drawn from one diffuse surface falls off with incidence as cos(theta)
// (Lambert), floored so that a grazing hit stays finite.
double incidence_loss_db(double cos_incidence) noexcept {
  return 10.0 * std::log10(std::max(std::abs(cos_incidence), 1e-3));
}

}  // namespace

RadarSimulator::RadarSimulator(const RadarConfig& config, const Trajectory& trajectory,
                               const World& world, const MovingObjects* objects)
    : config_(config),
      trajectory_(trajectory),
      world_(world),
      objects_(objects),
      rng_(config.seed) {
  validate(config_);
  walls_ = find_mirror_walls(world_, config_.min_ghost_wall_area_m2);
  const auto rays = static_cast<std::size_t>(config_.azimuth_rays) *
                    static_cast<std::size_t>(config_.elevation_rays);
  candidates_.reserve(rays);
  candidate_power_.reserve(rays);
  keys_.reserve(rays);
  chosen_.reserve(rays);
  cells_.reserve(rays);
  chosen_candidate_.reserve(config_.max_targets);
  unsorted_.reserve(config_.max_targets);
}

std::size_t RadarSimulator::simulate_cycle(TimeNs t, std::vector<drivers::can::CanFrame>& frames,
                                           std::vector<RadarTargetTruth>& truth) {
  const RadarMotion motion = radar_motion(trajectory_.state(t), config_.radar_in_body);
  cast_candidates(motion, t);
  limit_per_resolution_cell(motion);

  // Spurious targets are a fraction of what the list would hold; when it is full they take the
  // place of the weakest-drawn surface targets, as in a sensor whose list length is fixed.
  const std::size_t max = config_.max_targets;
  const std::size_t full = std::min(candidates_.size(), max);
  const std::size_t clutter =
      std::min(random_count(config_.clutter_fraction * static_cast<double>(full)), max);
  const std::size_t ghosts =
      std::min(random_count(config_.ghost_fraction * static_cast<double>(full)), max - clutter);
  const std::size_t surface = std::min(candidates_.size(), max - clutter - ghosts);
  select_weighted(candidate_power_, surface, rng_, keys_, chosen_);

  unsorted_.clear();
  for (const std::size_t i : chosen_) add_surface_target(candidates_[i], motion, unsorted_);
  const std::size_t real = unsorted_.size();
  // Most surface targets have no image (they lie on the wall, or their image falls outside the
  // view), so each ghost tries a few random sources before it is given up: ghosts then reach
  // their fraction wherever the scene can make them, and are fewer only where it cannot.
  constexpr int kGhostTries = 8;
  for (std::size_t g = 0; g < ghosts && real > 0; ++g) {
    for (int attempt = 0; attempt < kGhostTries; ++attempt) {
      const auto pick =
          std::min(real - 1, static_cast<std::size_t>(uniform_(rng_) * static_cast<double>(real)));
      const RadarTargetTruth source = unsorted_[pick];  // a copy: add_ghost appends
      if (add_ghost(source, candidates_[chosen_[pick]], motion, unsorted_)) break;
    }
  }
  for (std::size_t c = 0; c < clutter; ++c) add_clutter(unsorted_);

  // The list goes out nearest first, whatever the kind, so nothing in the frame order gives a
  // ghost or clutter target away.
  std::sort(unsorted_.begin(), unsorted_.end(),
            [](const auto& a, const auto& b) { return a.measured.range_m < b.measured.range_m; });
  truth.assign(unsorted_.begin(), unsorted_.end());

  SmartmicroHeader header;
  header.cycle_duration_s = 1.0 / config_.cycle_rate_hz;
  header.cycle_count = cycle_count_++;
  encode_radar_cycle(header, truth, config_.base_id, t + config_.frame_ready_delay_ns, frames);
  return truth.size();
}

void RadarSimulator::cast_candidates(const RadarMotion& motion, TimeNs t) {
  candidates_.clear();
  candidate_power_.clear();
  const Eigen::Matrix3d rotation = motion.world_from_radar.linear();
  const Eigen::Vector3d origin = motion.world_from_radar.translation();
  const double az_step = 2.0 * config_.azimuth_half_fov_rad / config_.azimuth_rays;
  const double el_step = 2.0 * config_.elevation_half_fov_rad / config_.elevation_rays;
  const auto max_range = static_cast<float>(config_.max_range_m);
  if (objects_ != nullptr) objects_now_.update(*objects_, t);
  for (int i = 0; i < config_.azimuth_rays; ++i) {
    for (int j = 0; j < config_.elevation_rays; ++j) {
      Spherical direction;
      direction.range_m = 1.0;
      direction.azimuth_rad = -config_.azimuth_half_fov_rad + (i + uniform_(rng_)) * az_step;
      direction.elevation_rad = -config_.elevation_half_fov_rad + (j + uniform_(rng_)) * el_step;
      const Eigen::Vector3d d = rotation * from_spherical(direction);
      const Ray ray{origin.cast<float>(), d.cast<float>().normalized()};
      std::optional<Hit> hit = world_.cast(ray, max_range);
      Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
      if (objects_ != nullptr) {
        if (const auto moving = objects_now_.cast(ray, hit ? hit->distance : max_range, t)) {
          hit = moving->hit;
          velocity = moving->velocity.cast<double>();
        }
      }
      // A surface nearer than the minimum range is not reported but still hides what is behind.
      if (!hit || hit->distance < config_.min_range_m) continue;
      double rcs =
          hit->material.radar_rcs_dbsm + incidence_loss_db(hit->normal.cast<double>().dot(d));
      if (config_.noise_enabled) rcs += config_.rcs_sigma_db * normal_(rng_);
      const double power = received_power_db(rcs, hit->distance, config_.power_at_1m_db);
      if (power - config_.noise_floor_db < config_.min_snr_db) continue;
      candidates_.push_back(
          {origin + static_cast<double>(hit->distance) * d, velocity, hit->primitive_id, rcs});
      candidate_power_.push_back(power);
    }
  }
}

void RadarSimulator::limit_per_resolution_cell(const RadarMotion& motion) {
  if (config_.max_targets_per_cell == 0) return;
  const Eigen::Isometry3d radar_from_world = motion.world_from_radar.inverse();
  const Eigen::Matrix3d to_radar = radar_from_world.linear();
  cells_.clear();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const Candidate& c = candidates_[i];
    const Eigen::Vector3d p = radar_from_world * c.world_position;
    const double v = radial_speed(p, to_radar * c.world_velocity, motion.velocity);
    cells_.push_back({{static_cast<std::int64_t>(std::floor(p.norm() / config_.range_resolution_m)),
                       static_cast<std::int64_t>(std::floor(v / config_.doppler_resolution_mps))},
                      i});
  }
  // Cell by cell, strongest first; the index breaks ties, so the order is total.
  std::sort(cells_.begin(), cells_.end(), [this](const auto& a, const auto& b) {
    if (a.first != b.first) return a.first < b.first;
    if (candidate_power_[a.second] != candidate_power_[b.second]) {
      return candidate_power_[a.second] > candidate_power_[b.second];
    }
    return a.second < b.second;
  });
  chosen_.clear();
  std::size_t in_cell = 0;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    in_cell = k > 0 && cells_[k].first == cells_[k - 1].first ? in_cell + 1 : 0;
    if (in_cell < config_.max_targets_per_cell) chosen_.push_back(cells_[k].second);
  }
  // Back into cast order, so that the draws that follow do not depend on the sort.
  std::sort(chosen_.begin(), chosen_.end());
  for (std::size_t k = 0; k < chosen_.size(); ++k) {
    candidates_[k] = candidates_[chosen_[k]];
    candidate_power_[k] = candidate_power_[chosen_[k]];
  }
  candidates_.resize(chosen_.size());
  candidate_power_.resize(chosen_.size());
}

std::size_t RadarSimulator::random_count(double expected) {
  // floor(expected) plus one with the fractional part's probability: the mean is `expected`.
  const double whole = std::floor(expected);
  const bool extra = uniform_(rng_) < expected - whole;
  return static_cast<std::size_t>(whole) + (extra ? 1 : 0);
}

void RadarSimulator::add_surface_target(const Candidate& c, const RadarMotion& motion,
                                        std::vector<RadarTargetTruth>& truth) {
  RadarTargetTruth target;
  target.kind = RadarTargetKind::kSurface;
  target.primitive_id = c.primitive_id;
  target.moving = !c.world_velocity.isZero(0.0);
  target.position = motion.world_from_radar.inverse() * c.world_position;
  const Eigen::Vector3d velocity_radar =
      motion.world_from_radar.linear().transpose() * c.world_velocity;
  target.radial_speed_mps = radial_speed(target.position, velocity_radar, motion.velocity);
  measure(target, c.rcs_dbsm);
  truth.push_back(target);
}

bool RadarSimulator::add_ghost(const RadarTargetTruth& source, const Candidate& c,
                               const RadarMotion& motion, std::vector<RadarTargetTruth>& truth) {
  const Eigen::Vector3d radar = motion.world_from_radar.translation();
  // Of the walls that make an image, the nearest image is the strongest path.
  std::optional<Mirrored> best;
  for (const MirrorWall& wall : walls_) {
    const auto image = mirror_through(wall, radar, c.world_position, c.world_velocity);
    if (image && (!best || (image->position - radar).squaredNorm() <
                               (best->position - radar).squaredNorm())) {
      best = image;
    }
  }
  if (!best) return false;
  RadarTargetTruth ghost;
  ghost.kind = RadarTargetKind::kGhost;
  ghost.primitive_id = source.primitive_id;
  ghost.moving = source.moving;
  ghost.position = motion.world_from_radar.inverse() * best->position;
  const Spherical s = to_spherical(ghost.position);
  if (s.range_m < config_.min_range_m || s.range_m > config_.max_range_m ||
      std::abs(s.azimuth_rad) > config_.azimuth_half_fov_rad ||
      std::abs(s.elevation_rad) > config_.elevation_half_fov_rad) {
    return false;
  }
  const double rcs = c.rcs_dbsm - config_.ghost_loss_db;
  if (received_power_db(rcs, s.range_m, config_.power_at_1m_db) - config_.noise_floor_db <
      config_.min_snr_db) {
    return false;
  }
  const Eigen::Vector3d velocity_radar =
      motion.world_from_radar.linear().transpose() * best->velocity;
  ghost.radial_speed_mps = radial_speed(ghost.position, velocity_radar, motion.velocity);
  measure(ghost, rcs);
  truth.push_back(ghost);
  return true;
}

void RadarSimulator::add_clutter(std::vector<RadarTargetTruth>& truth) {
  const auto between = [this](double lo, double hi) { return lo + (hi - lo) * uniform_(rng_); };
  Spherical s;
  s.azimuth_rad = between(-config_.azimuth_half_fov_rad, config_.azimuth_half_fov_rad);
  s.elevation_rad = between(-config_.elevation_half_fov_rad, config_.elevation_half_fov_rad);
  s.range_m = between(config_.min_range_m, config_.max_range_m);
  RadarTargetTruth clutter;
  clutter.kind = RadarTargetKind::kClutter;
  clutter.primitive_id = kNoPrimitive;
  clutter.position = from_spherical(s);
  clutter.radial_speed_mps = between(-config_.clutter_max_speed_mps, config_.clutter_max_speed_mps);
  // Clutter is weak: RCS uniform in -10 .. 5 dBsm.
  measure(clutter, between(-10.0, 5.0));
  truth.push_back(clutter);
}

void RadarSimulator::measure(RadarTargetTruth& target, double rcs_dbsm) {
  const Spherical s = to_spherical(target.position);
  target.range_m = s.range_m;
  target.azimuth_rad = s.azimuth_rad;
  target.elevation_rad = s.elevation_rad;
  SmartmicroTarget& m = target.measured;
  m.range_m = s.range_m;
  m.azimuth_rad = s.azimuth_rad;
  m.elevation_rad = s.elevation_rad;
  m.radial_speed_mps = target.radial_speed_mps;
  if (config_.noise_enabled) {
    m.range_m = std::max(0.0, m.range_m + config_.range_sigma_per_m * s.range_m * normal_(rng_));
    m.azimuth_rad += config_.azimuth_sigma_rad * normal_(rng_);
    m.elevation_rad += config_.elevation_sigma_rad * normal_(rng_);
    m.radial_speed_mps += config_.radial_speed_sigma_mps * normal_(rng_);
  }
  m.rcs_dbsm = rcs_dbsm;
  m.power_db = received_power_db(rcs_dbsm, s.range_m, config_.power_at_1m_db);
  m.noise_db = config_.noise_floor_db;
}

}  // namespace lrodom::sim
