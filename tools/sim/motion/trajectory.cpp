#include "tools/sim/motion/trajectory.hpp"

#include <cmath>

namespace lrodom::sim {

Trajectory::Trajectory(const TrajectoryConfig& config)
    : path_(config.waypoints),
      profile_(config.speed, path_.length()),
      start_ns_(config.start_ns),
      end_ns_(config.start_ns + std::llround(profile_.duration() * 1e9)) {}

BodyState Trajectory::state(TimeNs t) const noexcept {
  const ProgressState progress = profile_.at(core::to_seconds(t - start_ns_));
  const PathPoint p = path_.at(progress.distance);

  // Frame: x along the tangent, y = up x tangent (horizontal, to the left), z = x cross y.
  const Eigen::Vector3d& x = p.tangent;
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ().cross(x);
  const double n_norm = n.norm();
  const Eigen::Vector3d y = n / n_norm;
  const Eigen::Vector3d z = x.cross(y);
  Eigen::Matrix3d rotation;
  rotation << x, y, z;

  // Body rates from the frame's time derivatives: dx/dt = w x x etc. give
  // w_x = (dy/dt).z, w_y = -(dx/dt).z, w_z = (dx/dt).y, with dx/dt = curvature * speed and
  // dy/dt = (dn - y (y.dn)) / |n| for dn = up x dx/dt; y.z = 0 drops the second term.
  const Eigen::Vector3d dx = p.curvature * progress.speed;
  const Eigen::Vector3d dn = Eigen::Vector3d::UnitZ().cross(dx);

  BodyState s;
  s.time_ns = t;
  s.position = p.position;
  s.orientation = Eigen::Quaterniond(rotation);
  s.velocity = x * progress.speed;
  s.acceleration = p.curvature * (progress.speed * progress.speed) + x * progress.acceleration;
  s.angular_velocity = {dn.dot(z) / n_norm, -dx.dot(z), dx.dot(y)};
  return s;
}

}  // namespace lrodom::sim
