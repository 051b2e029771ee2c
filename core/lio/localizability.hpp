#pragma once
// Which directions of the pose a scan's point-to-plane constraints really determine, in the
// manner of X-ICP's localisability (Tuna et al.) and Zhang, Kaess and Singh's degeneracy
// analysis: the eigenvectors of the position block and of the rotation block of the points'
// information give the candidate directions; along each, only the points whose constraint is
// well aligned with it count, each by how well. A long smooth tunnel leaves its axis to a few
// fixtures: thousands of wall points with plane-fit normals a few degrees off add up to a large
// but spurious information along it (and pull the estimate), while their aligned count is zero.
//
// The filter removes the degenerate directions from the LiDAR's information and gradient
// (solution remapping): the IMU's prediction and the radar's Doppler carry them.

#include <Eigen/Core>
#include <cstdint>
#include <span>

namespace lrodom::core {

struct LocalizabilityConfig {
  // A point constrains a direction when its unit constraint's projection on it is at least this:
  // for position, the plane's normal within 60 deg of the direction.
  double min_alignment = 0.5;
  // A direction is determined when the aligned points' projections add up to at least this:
  // about this many points on surfaces facing it.
  double min_localizability = 20.0;
};

// A point's constraint, normalised: the plane's normal (world frame) and, for rotation, the
// Jacobian's rotation part divided by the point's range (a lever arm of one).
using UnitConstraint = Eigen::Matrix<double, 6, 1>;

struct Localizability {
  // Columns: the eigenvectors of the position block (world frame) and of the rotation block
  // (body frame), smallest eigenvalue first.
  Eigen::Matrix3d position_directions = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d rotation_directions = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // localisability along each direction
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();
  // Projects a 6-vector of (position, rotation) onto the determined directions.
  Eigen::Matrix<double, 6, 6> projector = Eigen::Matrix<double, 6, 6>::Identity();
  std::uint32_t degenerate_directions = 0;
};

// information: the points' summed information (position then rotation); constraints: every
// point that entered it. Never allocates.
Localizability analyse_localizability(const Eigen::Matrix<double, 6, 6>& information,
                                      std::span<const UnitConstraint> constraints,
                                      const LocalizabilityConfig& config) noexcept;

}  // namespace lrodom::core
