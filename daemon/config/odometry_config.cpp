#include "daemon/config/odometry_config.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

#include "daemon/config/yaml_map.hpp"

namespace lrodom::daemon {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// Field readers: the field's current value is the default, so core's defaults are the file's.
void read(YamlMap& m, std::string_view key, double& field, const Range& range) {
  field = m.number(key, field, range);
}
// A float's default is written as the shortest text that reads back to the same float (0.7,
// not the double nearest 0.7f, 0.699999988079071).
void read(YamlMap& m, std::string_view key, float& field, const Range& range) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), field).ptr;
  const double shortest = std::strtod(std::string(text.data(), end).c_str(), nullptr);
  field = static_cast<float>(m.number(key, shortest, range));
}
template <typename Int>
void read(YamlMap& m, std::string_view key, Int& field, std::uint64_t lo, std::uint64_t hi) {
  field = static_cast<Int>(m.integer(key, field, lo, hi));
}
void read(YamlMap& m, std::string_view key, bool& field) { field = m.boolean(key, field); }
// An angle kept in radians, written in degrees; its default to 1e-9 deg, so that 60 deg kept as
// 60 pi / 180 is written 60, not 59.99999999999999.
void read_deg(YamlMap& m, std::string_view key, double& rad, const Range& deg_range) {
  const double deg = std::round(rad * kDegPerRad * 1e9) / 1e9;
  rad = m.number(key, deg, deg_range) / kDegPerRad;
}
// A time kept in nanoseconds, written in seconds (divided, so 300 ms is written 0.3).
void read_ns(YamlMap& m, std::string_view key, core::TimeNs& ns, const Range& s_range) {
  ns = static_cast<core::TimeNs>(
      std::llround(m.number(key, static_cast<double>(ns) / 1e9, s_range) * 1e9));
}

const Range kPositive = above(0.0);
const Range kProbability{0.0, 1.0, true, true};  // strictly between 0 and 1

void read_ego_velocity(YamlMap m, core::EgoVelocityConfig& c) {
  YamlMap g = m.map("gate");
  read(g, "min_range_m", c.gate.min_range_m, at_least(0.0, "m"));
  read(g, "max_range_m", c.gate.max_range_m, above(0.0, "m"));
  if (c.gate.max_range_m <= c.gate.min_range_m) {
    g.fail(g.path_of("max_range_m"), format_number(c.gate.max_range_m) +
                                         " is not allowed (above min_range_m)");
  }
  read_deg(g, "max_abs_azimuth_deg", c.gate.max_abs_azimuth_rad, between(0.0, 90.0, "deg"));
  read_deg(g, "max_abs_elevation_deg", c.gate.max_abs_elevation_rad, between(0.0, 90.0, "deg"));
  read(g, "min_snr_db", c.gate.min_snr_db, Range{});
  g.finish();
  read(m, "inlier_threshold_mps", c.inlier_threshold_mps, above(0.0, "m/s"));
  read(m, "outlier_probability", c.outlier_probability, Range{0.0, 1.0, false, true});
  read(m, "success_probability", c.success_probability, kProbability);
  if (core::ransac_iterations(c.outlier_probability, c.success_probability) >
      core::kMaxRansacIterations) {
    m.fail(m.path_of("outlier_probability"),
           format_number(c.outlier_probability) + " is not allowed (with success_probability " +
               format_number(c.success_probability) + " it asks for more than " +
               std::to_string(core::kMaxRansacIterations) + " RANSAC iterations)");
  }
  read(m, "zero_velocity_threshold_mps", c.zero_velocity_threshold_mps, at_least(0.0, "m/s"));
  read(m, "max_condition_number", c.max_condition_number, at_least(1.0));
  const std::vector<double> sigma =
      m.numbers("max_sigma_mps", {c.max_sigma_mps.x(), c.max_sigma_mps.y(), c.max_sigma_mps.z()},
                {3}, above(0.0, "m/s"), "sigmas x, y, z");
  c.max_sigma_mps = Eigen::Vector3d(sigma[0], sigma[1], sigma[2]);
  read(m, "min_dynamic_snr_db", c.min_dynamic_snr_db, Range{});
  read(m, "prior_gate_sq", c.prior_gate_sq, kPositive);
  read(m, "min_prior_inliers", c.min_prior_inliers, 3, 256);
  read(m, "seed", c.seed, 0, UINT64_MAX);
  m.finish();
}

void read_selector(YamlMap m, core::SelectorConfig& c) {
  c.mode = m.enumeration("mode", c.mode, core::kSelectorModeNames);
  {
    YamlMap d = m.map("degeneracy");
    core::DegeneracyConfig& g = c.degeneracy;
    g.scan_decision = d.enumeration("scan_decision", g.scan_decision, core::kScanDecisionNames);
    read(d, "min_decided_sectors", g.min_decided_sectors, 1, 16);
    g.match_rule = d.enumeration("match_rule", g.match_rule, core::kMatchRuleNames);
    read(d, "match_distance_m", g.match_distance_m, above(0.0, "m"));
    read(d, "usable_ratio", g.usable_ratio, between(0.0, 1.0));
    read(d, "sector_usable_ratio", g.sector_usable_ratio, between(0.0, 1.0));
    read(d, "min_static_points", g.min_static_points, 1, 256);
    read(d, "min_sector_points", g.min_sector_points, 1, 256);
    read(d, "hysteresis_scans", g.hysteresis_scans, 0, 1000);
    read(d, "line_of_sight_ring_window_deg", g.line_of_sight_ring_window_deg,
         between(0.0, 10.0, "deg"));
    read(d, "line_of_sight_azimuth_window_deg", g.line_of_sight_azimuth_window_deg,
         between(0.0, 10.0, "deg"));
    read(d, "line_of_sight_min_share", g.line_of_sight_min_share, between(0.0, 1.0));
    YamlMap v = d.map("coverage");
    read_deg(v, "min_elevation_deg", g.coverage.min_elevation_rad, between(-90.0, 90.0, "deg"));
    read_deg(v, "max_elevation_deg", g.coverage.max_elevation_rad, between(-90.0, 90.0, "deg"));
    read_deg(v, "margin_deg", g.coverage.margin_rad, between(0.0, 10.0, "deg"));
    read(v, "min_range_m", g.coverage.min_range_m, at_least(0.0, "m"));
    read(v, "max_range_m", g.coverage.max_range_m, above(0.0, "m"));
    v.finish();
    d.finish();
  }
  {
    YamlMap d = m.map("dynamic");
    read(d, "radius_m", c.dynamic.radius_m, above(0.0, "m"));
    read(d, "gate_sq", c.dynamic.gate_sq, kPositive);
    read(d, "object_extent_sigma_m", c.dynamic.object_extent_sigma_m, at_least(0.0, "m"));
    read(d, "memory_s", c.dynamic.memory_s, between(0.0, 2.0, "s"));
    read(d, "confirm_radius_m", c.dynamic.confirm_radius_m, at_least(0.0, "m"));
    d.finish();
  }
  {
    YamlMap s = m.map("sectors");
    read(s, "count", c.sectors.sectors, 1, core::kMaxRadarSectors);
    read_deg(s, "half_fov_deg", c.sectors.half_fov_rad, Range{0.0, 90.0, true, true, "deg"});
    s.finish();
  }
  {
    YamlMap n = m.map("noise");
    read(n, "range_sigma_per_m", c.noise.range_sigma_per_m, kPositive);
    read(n, "azimuth_sigma_sin", c.noise.azimuth_sigma_sin, Range{0.0, 1.0, true, false});
    read(n, "elevation_sigma_sin", c.noise.elevation_sigma_sin, Range{0.0, 1.0, true, false});
    n.finish();
  }
  read(m, "max_lidar_points", c.max_lidar_points, 1000, 1'000'000);
  read(m, "grid_buckets", c.grid_buckets, 1024, std::uint64_t{1} << 24);
  read(m, "grid_cell_m", c.grid_cell_m, at_least(0.0, "m"));
  m.finish();
}

void read_lio(YamlMap m, core::LioConfig& c) {
  {
    YamlMap n = m.map("imu_noise");
    read(n, "gyro_noise", c.imu_noise.gyro_noise, kPositive);
    read(n, "accel_noise", c.imu_noise.accel_noise, kPositive);
    read(n, "gyro_bias_walk", c.imu_noise.gyro_bias_walk, kPositive);
    read(n, "accel_bias_walk", c.imu_noise.accel_bias_walk, kPositive);
    n.finish();
  }
  {
    YamlMap i = m.map("init");
    read(i, "init_window_s", c.init.init_window_s, between(0.1, 10.0, "s"));
    read(i, "gyro_still_radps", c.init.gyro_still_radps, kPositive);
    read(i, "accel_still_mps2", c.init.accel_still_mps2, kPositive);
    read(i, "max_still_rate_radps", c.init.max_still_rate_radps, kPositive);
    read(i, "max_still_speed_mps", c.init.max_still_speed_mps, kPositive);
    read(i, "moving_after_s", c.init.moving_after_s, between(0.1, 60.0, "s"));
    i.finish();
  }
  {
    YamlMap d = m.map("downsample");
    read(d, "voxel_size_m", c.downsample.voxel_size_m, between(0.01, 10.0, "m"));
    read(d, "max_voxels", c.downsample.max_voxels, 1000, 1'000'000);
    d.finish();
  }
  {
    YamlMap v = m.map("map");
    read(v, "voxel_size_m", c.map.voxel_size_m, between(0.05, 10.0, "m"));
    read(v, "max_voxels", c.map.max_voxels, 1000, 10'000'000);
    read(v, "points_per_voxel", c.map.points_per_voxel, 5, 100);
    read(v, "min_point_spacing_m", c.map.min_point_spacing_m, at_least(0.0, "m"));
    if (c.map.min_point_spacing_m > c.map.voxel_size_m) {
      v.fail(v.path_of("min_point_spacing_m"),
             format_number(c.map.min_point_spacing_m) + " is not allowed (at most voxel_size_m)");
    }
    read(v, "max_distance_m", c.map.max_distance_m, above(0.0, "m"));
    read(v, "sweep_travel_m", c.map.sweep_travel_m, at_least(0.0, "m"));
    read(v, "knn_reach_voxels", c.map.knn_reach_voxels, 1, 3);
    v.finish();
  }
  read(m, "max_iterations", c.max_iterations, 1, 20);
  read(m, "convergence", c.convergence, kPositive);
  read(m, "research_distance_m", c.research_distance_m, at_least(0.0, "m"));
  read(m, "research_angle_rad", c.research_angle_rad, at_least(0.0, "rad"));
  read(m, "plane_neighbours", c.plane_neighbours, 3, 20);
  read(m, "max_neighbour_distance_m", c.max_neighbour_distance_m, above(0.0, "m"));
  read(m, "plane_tolerance_m", c.plane_tolerance_m, above(0.0, "m"));
  read(m, "min_point_weight", c.min_point_weight, Range{0.0, 1.0, false, true});
  read(m, "lidar_noise_var_m2", c.lidar_noise_var_m2, above(0.0, "m^2"));
  read(m, "min_range_m", c.min_range_m, at_least(0.0, "m"));
  read(m, "min_effective_points", c.min_effective_points, 6, 100'000);
  read(m, "use_radar_points", c.use_radar_points);
  read(m, "radar_max_neighbour_distance_m", c.radar_max_neighbour_distance_m, above(0.0, "m"));
  read(m, "radar_plane_tolerance_m", c.radar_plane_tolerance_m, above(0.0, "m"));
  read(m, "radar_residual_gate_sq", c.radar_residual_gate_sq, kPositive);
  read(m, "use_radar_velocity", c.use_radar_velocity);
  read(m, "radar_velocity_floor_mps", c.radar_velocity_floor_mps, above(0.0, "m/s"));
  read(m, "radar_velocity_gate_sq", c.radar_velocity_gate_sq, kPositive);
  read(m, "radar_velocity_recovery_s", c.radar_velocity_recovery_s, at_least(0.0, "s"));
  read(m, "radar_state_support_mps", c.radar_state_support_mps, above(0.0, "m/s"));
  read(m, "radar_min_state_support", c.radar_min_state_support, 0, 256);
  read(m, "max_imu_gap_s", c.max_imu_gap_s, above(0.0, "s"));
  read(m, "max_imu_rate_radps", c.max_imu_rate_radps, above(0.0, "rad/s"));
  read(m, "max_imu_accel_mps2", c.max_imu_accel_mps2, above(0.0, "m/s^2"));
  read(m, "max_position_step_m", c.max_position_step_m, above(0.0, "m"));
  read(m, "max_rotation_step_rad", c.max_rotation_step_rad, above(0.0, "rad"));
  {
    YamlMap l = m.map("localizability");
    read(l, "min_alignment", c.localizability.min_alignment, Range{0.0, 1.0, true, false});
    read(l, "min_localizability", c.localizability.min_localizability, kPositive);
    l.finish();
  }
  read(m, "degeneracy_aware", c.degeneracy_aware);
  read(m, "init_accel_bias_sigma", c.init_accel_bias_sigma, kPositive);
  read(m, "init_gyro_bias_sigma", c.init_gyro_bias_sigma, kPositive);
  read(m, "init_velocity_sigma", c.init_velocity_sigma, kPositive);
  read(m, "init_still_velocity_sigma", c.init_still_velocity_sigma, kPositive);
  read(m, "init_tilt_sigma", c.init_tilt_sigma, kPositive);
  read(m, "init_gravity_sigma", c.init_gravity_sigma, kPositive);
  read(m, "max_scan_points", c.max_scan_points, 1000, 1'000'000);
  read(m, "max_radar_points", c.max_radar_points, 16, 4096);
  read(m, "pose_history", c.pose_history, 64, 100'000);
  m.finish();
}

}  // namespace

core::PipelineConfig read_odometry(YamlMap& m) {
  core::PipelineConfig c;
  c.method = m.enumeration("method", c.method, core::kOdometryMethodNames);
  read(m, "radar_velocity_prior", c.radar_velocity_prior);
  read(m, "imu_buffer", c.imu_buffer, 16, 100'000);
  read_ns(m, "feed_lag_s", c.feed_lag_ns, between(0.0, 5.0, "s"));
  read_ns(m, "max_radar_age_s", c.max_radar_age_ns, above(0.0, "s"));
  read_ego_velocity(m.map("ego_velocity"), c.ego_velocity);
  read_selector(m.map("selector"), c.selector);
  read_lio(m.map("lio"), c.lio);
  m.finish();
  return c;
}

}  // namespace lrodom::daemon
