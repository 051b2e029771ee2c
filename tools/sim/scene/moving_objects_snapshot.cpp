#include "tools/sim/scene/moving_objects_snapshot.hpp"

#include <cmath>

namespace lrodom::sim {

void MovingObjectsSnapshot::update(const MovingObjects& objects, TimeNs t) {
  objects_ = &objects;
  time_ = t;
  const auto list = objects.objects();
  entries_.resize(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    Entry& e = entries_[i];
    e.state = list[i].state(t);
    e.size = 2.0f * e.state.box.half_size;
    const auto travel = static_cast<float>(e.state.velocity.norm() * kMaxSpanS);
    e.radius = e.state.box.half_size.norm() + travel;
    e.material = &list[i].material();
  }
}

std::optional<MovingHit> MovingObjectsSnapshot::cast(const Ray& ray, float max_range,
                                                     TimeNs t) const noexcept {
  const double span = core::to_seconds(t - time_);
  if (objects_ == nullptr) return std::nullopt;
  if (std::abs(span) > kMaxSpanS) return objects_->cast(ray, max_range, t);
  const auto dt = static_cast<float>(span);
  std::optional<MovingHit> nearest;
  float limit = max_range;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    // Bounding sphere around the box at the update, grown by its travel: the ray must pass
    // within the radius of its centre, somewhere in [0, limit].
    const Eigen::Vector3f to_center = e.state.box.center - ray.origin;
    const float along = to_center.dot(ray.direction);
    if (along + e.radius < 0.0f || along - e.radius > limit) continue;
    if (to_center.squaredNorm() - along * along > e.radius * e.radius) continue;

    ObjectState moved = e.state;
    const Eigen::Vector3f center = e.state.box.center + dt * e.state.velocity;
    moved.yaw = e.state.yaw + dt * e.state.yaw_rate;
    moved.box = make_box(center, e.size, moved.yaw);
    const std::optional<SurfaceHit> hit = intersect(moved.box, ray, limit);
    if (!hit || (nearest && hit->distance >= nearest->hit.distance)) continue;
    const Eigen::Vector3f point = ray.origin + hit->distance * ray.direction;
    nearest = MovingHit{Hit{hit->distance, hit->normal, MovingObjects::id_of(i), *e.material},
                        moved.point_velocity(point)};
    limit = hit->distance;
  }
  return nearest;
}

}  // namespace lrodom::sim
