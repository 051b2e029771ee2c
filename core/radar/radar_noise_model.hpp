#pragma once
// Measurement noise of one radar target, as the paper (Noh and Kim) states it: spreads given as
// distances that grow with range r, along the target's own range, azimuth and elevation axes.
// The covariance is what dynamic-point removal gates LiDAR points against.

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "core/common/radar_scan.hpp"

namespace lrodom::core {

struct RadarNoiseModel {
  // sigma_r = 0.00215 r along the line of sight.
  double range_sigma_per_m = 0.00215;
  // sigma_a = sin(0.5 deg) r, lateral (horizontal, perpendicular to the line of sight).
  double azimuth_sigma_sin = std::sin(0.5 * std::numbers::pi / 180.0);
  // sigma_e = sin(1 deg) r, vertical (perpendicular to the line of sight and to the lateral axis).
  double elevation_sigma_sin = std::sin(1.0 * std::numbers::pi / 180.0);
};

// Covariance (m^2, radar frame: x forward, y left, z up) of the target's position:
// C = R diag(sigma_r^2, sigma_a^2, sigma_e^2) R^T, R's columns the point's local unit axes
// (range: away from the radar; azimuth: towards positive azimuth, i.e. left; elevation: up).
//
// The axes come from the Cartesian position (x, y, z), not from the polar fields: the position is
// what consumers gate on, and it needs no trigonometry. r = |(x, y, z)|. A point on the z axis has
// no azimuth direction; there the lateral axis is taken as +y (the sensor cannot see there).
Eigen::Matrix3d radar_point_covariance(const RadarPoint& p, const RadarNoiseModel& m) noexcept;

}  // namespace lrodom::core
