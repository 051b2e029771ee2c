#include "core/radar/radar_noise_model.hpp"

#include <Eigen/Geometry>

namespace lrodom::core {

Eigen::Matrix3d radar_point_covariance(const RadarPoint& p, const RadarNoiseModel& m) noexcept {
  const Eigen::Vector3d position(p.x, p.y, p.z);
  const double r = position.norm();
  if (!(r > 0.0)) return Eigen::Matrix3d::Zero();  // no direction, and all spreads are 0 at r = 0
  const Eigen::Vector3d along = position / r;
  const double horizontal = std::hypot(position.x(), position.y());
  // d/d(azimuth) of the direction, normalised: (-sin a, cos a, 0).
  const Eigen::Vector3d lateral =
      horizontal > 0.0 ? Eigen::Vector3d(-position.y() / horizontal, position.x() / horizontal, 0.0)
                       : Eigen::Vector3d::UnitY();
  // along x lateral completes the right-handed frame and points towards positive elevation.
  const Eigen::Vector3d vertical = along.cross(lateral);

  Eigen::Matrix3d rotation;
  rotation << along, lateral, vertical;
  const Eigen::Vector3d sigma(m.range_sigma_per_m * r, m.azimuth_sigma_sin * r,
                              m.elevation_sigma_sin * r);
  return rotation * sigma.array().square().matrix().asDiagonal() * rotation.transpose();
}

}  // namespace lrodom::core
