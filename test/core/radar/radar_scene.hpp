#pragma once
// Hand-built radar scans for the ego-velocity tests and benchmark. Truth comes from geometry:
// a static target's radial speed is -u . v_radar, a moving one's -u . (v_radar - v_object),
// with u computed from the point's stored (float) position.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/common/radar_scan.hpp"

namespace lrodom::core::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

// A target at (range, azimuth, elevation) whose radial speed is that of an object moving with
// object_velocity (zero: static) seen from a radar moving with radar_velocity, plus doppler_noise.
inline RadarPoint make_target(double range_m, double azimuth_rad, double elevation_rad,
                              const Eigen::Vector3d& radar_velocity,
                              const Eigen::Vector3d& object_velocity = Eigen::Vector3d::Zero(),
                              double snr_db = 20.0, double doppler_noise_mps = 0.0) {
  RadarPoint p{};
  const double horizontal = range_m * std::cos(elevation_rad);
  p.x = static_cast<float>(horizontal * std::cos(azimuth_rad));
  p.y = static_cast<float>(horizontal * std::sin(azimuth_rad));
  p.z = static_cast<float>(range_m * std::sin(elevation_rad));
  p.range_m = static_cast<float>(range_m);
  p.azimuth_rad = static_cast<float>(azimuth_rad);
  p.elevation_rad = static_cast<float>(elevation_rad);
  const Eigen::Vector3d u = Eigen::Vector3d(p.x, p.y, p.z).normalized();
  p.radial_speed_mps =
      static_cast<float>(-u.dot(radar_velocity - object_velocity) + doppler_noise_mps);
  p.rcs_dbsm = 0.0f;
  p.snr_db = static_cast<float>(snr_db);
  return p;
}

inline void push(RadarScan& scan, const RadarPoint& p) { scan.points[scan.count++] = p; }

// The tests' reference geometry: 30 static targets on a 6 x 5 grid, azimuth -50 .. 50 deg,
// elevation -20 .. 20 deg, ranges 5 .. 62 m.
inline int grid_azimuth_count() { return 6; }
inline int grid_elevation_count() { return 5; }
inline double grid_azimuth(int i) { return (-50.0 + 20.0 * i) * kDeg; }
inline double grid_elevation(int j) { return (-20.0 + 10.0 * j) * kDeg; }
inline double grid_range(int i, int j) { return 5.0 + 2.0 * (i * 5 + j); }

inline void add_static_grid(RadarScan& scan, const Eigen::Vector3d& radar_velocity,
                            double snr_db = 20.0) {
  for (int i = 0; i < grid_azimuth_count(); ++i) {
    for (int j = 0; j < grid_elevation_count(); ++j) {
      push(scan, make_target(grid_range(i, j), grid_azimuth(i), grid_elevation(j), radar_velocity,
                             Eigen::Vector3d::Zero(), snr_db));
    }
  }
}

}  // namespace lrodom::core::test
