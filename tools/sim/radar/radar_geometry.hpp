#pragma once
// Where the radar is and how it moves, and the spherical coordinates it measures in: range,
// azimuth (positive to the left) and elevation (positive up) in the radar frame (x forward,
// y left, z up), as drivers/smartmicro turns them back into points.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tools/sim/motion/trajectory.hpp"

namespace lrodom::sim {

struct RadarMotion {
  Eigen::Isometry3d world_from_radar = Eigen::Isometry3d::Identity();
  // The radar's own velocity, in the radar frame: v_r = R_br^T (R_wb^T v_world + w_body x t_br),
  // the body's velocity plus the lever arm's, rotated into the radar frame.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

RadarMotion radar_motion(const BodyState& body, const Eigen::Isometry3d& radar_in_body) noexcept;

struct Spherical {
  double range_m = 0;
  double azimuth_rad = 0;
  double elevation_rad = 0;
};

Spherical to_spherical(const Eigen::Vector3d& p) noexcept;
// x = r cos(el) cos(az), y = r cos(el) sin(az), z = r sin(el).
Eigen::Vector3d from_spherical(const Spherical& s) noexcept;

// Rate of change of the range to a point at p (radar frame, non-zero) moving with velocity
// target_velocity, both velocities in the radar frame: u . (v_target - v_radar). Negative when
// the two approach; for a static target it is -(u . v_radar).
double radial_speed(const Eigen::Vector3d& p, const Eigen::Vector3d& target_velocity,
                    const Eigen::Vector3d& radar_velocity) noexcept;

}  // namespace lrodom::sim
