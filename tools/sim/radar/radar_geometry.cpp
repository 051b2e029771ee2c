#include "tools/sim/radar/radar_geometry.hpp"

#include <cmath>

namespace lrodom::sim {

RadarMotion radar_motion(const BodyState& body, const Eigen::Isometry3d& radar_in_body) noexcept {
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
  world_from_body.linear() = body.orientation.normalized().toRotationMatrix();
  world_from_body.translation() = body.position;
  RadarMotion m;
  m.world_from_radar = world_from_body * radar_in_body;
  const Eigen::Vector3d body_velocity = world_from_body.linear().transpose() * body.velocity;
  const Eigen::Vector3d lever = body.angular_velocity.cross(radar_in_body.translation());
  m.velocity = radar_in_body.linear().transpose() * (body_velocity + lever);
  return m;
}

Spherical to_spherical(const Eigen::Vector3d& p) noexcept {
  Spherical s;
  s.range_m = p.norm();
  s.azimuth_rad = std::atan2(p.y(), p.x());
  s.elevation_rad = std::atan2(p.z(), std::hypot(p.x(), p.y()));
  return s;
}

Eigen::Vector3d from_spherical(const Spherical& s) noexcept {
  const double ce = std::cos(s.elevation_rad);
  return s.range_m * Eigen::Vector3d(ce * std::cos(s.azimuth_rad), ce * std::sin(s.azimuth_rad),
                                     std::sin(s.elevation_rad));
}

double radial_speed(const Eigen::Vector3d& p, const Eigen::Vector3d& target_velocity,
                    const Eigen::Vector3d& radar_velocity) noexcept {
  return p.normalized().dot(target_velocity - radar_velocity);
}

}  // namespace lrodom::sim
