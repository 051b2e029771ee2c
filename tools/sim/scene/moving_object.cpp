#include "tools/sim/scene/moving_object.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lrodom::sim {
namespace {

// A loop may close up to this far apart (m); further and the object would visibly teleport.
constexpr double kLoopClosureTolerance = 1e-6;

// The arclength along the path and the direction of travel (+1 forward, -1 back) after
// travelling `route` metres along the route from its start.
struct RoutePosition {
  double s;
  double direction;
};

RoutePosition route_position(double route, double length, PathMode mode) noexcept {
  const double period = mode == PathMode::kLoop ? length : 2.0 * length;
  double w = std::fmod(route, period);
  if (w < 0.0) w += period;  // fmod keeps the sign of route; times before the reference wrap too
  if (mode == PathMode::kLoop || w <= length) return {w, 1.0};
  return {period - w, -1.0};
}

}  // namespace

Eigen::Vector3f ObjectState::point_velocity(const Eigen::Vector3f& point) const noexcept {
  const Eigen::Vector3f r = point - box.center;
  return velocity + Eigen::Vector3f(-yaw_rate * r.y(), yaw_rate * r.x(), 0.0f);
}

bool ObjectState::contains(const Eigen::Vector3f& point, float margin) const noexcept {
  const Eigen::Vector3f d = point - box.center;
  // Into the box frame: the transpose of the yaw rotation.
  const float x = box.cos_yaw * d.x() + box.sin_yaw * d.y();
  const float y = -box.sin_yaw * d.x() + box.cos_yaw * d.y();
  return std::abs(x) <= box.half_size.x() + margin && std::abs(y) <= box.half_size.y() + margin &&
         std::abs(d.z()) <= box.half_size.z() + margin;
}

MovingObject::MovingObject(const MovingObjectConfig& config)
    : path_(config.waypoints),
      kind_(config.kind),
      mode_(config.mode),
      speed_mps_(config.speed_mps),
      size_(config.size),
      start_offset_m_(config.start_offset_m),
      reference_ns_(config.reference_ns),
      material_(config.material) {
  if (!(config.speed_mps >= 0.0)) {
    throw std::invalid_argument("moving object: speed " + std::to_string(config.speed_mps) +
                                " m/s is negative (allowed: >= 0)");
  }
  if (!(config.size.minCoeff() > 0.0)) {
    throw std::invalid_argument("moving object: every size must be > 0 m");
  }
  if (config.mode == PathMode::kLoop &&
      (config.waypoints.front() - config.waypoints.back()).norm() > kLoopClosureTolerance) {
    throw std::invalid_argument("moving object: a loop path must end at its first waypoint");
  }
}

ObjectState MovingObject::state(TimeNs t) const noexcept {
  const double route = start_offset_m_ + speed_mps_ * core::to_seconds(t - reference_ns_);
  const RoutePosition rp = route_position(route, path_.length(), mode_);
  const PathPoint p = path_.at(rp.s);
  const double ds_dt = rp.direction * speed_mps_;

  const Eigen::Vector3d heading = rp.direction * p.tangent;
  const double yaw = std::atan2(heading.y(), heading.x());
  // d(yaw)/ds of the tangent, from the planar curvature; the same for either direction of travel
  // (the heading is the tangent turned by pi), so the sign comes from ds/dt alone.
  const double horizontal = p.tangent.x() * p.tangent.x() + p.tangent.y() * p.tangent.y();
  const double dyaw_ds =
      horizontal > 0.0
          ? (p.tangent.x() * p.curvature.y() - p.tangent.y() * p.curvature.x()) / horizontal
          : 0.0;

  const Eigen::Vector3d center = p.position + Eigen::Vector3d(0.0, 0.0, 0.5 * size_.z());
  ObjectState state;
  state.box = make_box(center.cast<float>(), size_.cast<float>(), static_cast<float>(yaw));
  state.yaw = static_cast<float>(yaw);
  state.velocity = (ds_dt * p.tangent).cast<float>();
  state.yaw_rate = static_cast<float>(ds_dt * dyaw_ds);
  return state;
}

std::optional<SurfaceHit> MovingObject::intersect(const Ray& ray, float max_distance,
                                                  TimeNs t) const noexcept {
  return sim::intersect(state(t).box, ray, max_distance);
}

}  // namespace lrodom::sim
