#include "tools/sim/scene/moving_objects.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace lrodom::sim {

MovingObjects::MovingObjects(std::vector<MovingObject> objects) : objects_(std::move(objects)) {
  if (objects_.size() > kMaxObjects) {
    throw std::invalid_argument("moving objects: " + std::to_string(objects_.size()) +
                                " objects, at most " + std::to_string(kMaxObjects) + " allowed");
  }
}

std::optional<MovingHit> MovingObjects::cast(const Ray& ray, float max_range,
                                             TimeNs t) const noexcept {
  std::optional<MovingHit> nearest;
  float limit = max_range;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const ObjectState state = objects_[i].state(t);
    const std::optional<SurfaceHit> hit = intersect(state.box, ray, limit);
    // Strictly nearer only: the earlier (lower) id keeps a tie.
    if (!hit || (nearest && hit->distance >= nearest->hit.distance)) continue;
    const Eigen::Vector3f point = ray.origin + hit->distance * ray.direction;
    nearest = MovingHit{Hit{hit->distance, hit->normal, id_of(i), objects_[i].material()},
                        state.point_velocity(point)};
    limit = hit->distance;
  }
  return nearest;
}

std::optional<ObjectState> MovingObjects::box_at(std::uint32_t id, TimeNs t) const noexcept {
  if (!is_moving_id(id) || id - kFirstId >= objects_.size()) return std::nullopt;
  return objects_[id - kFirstId].state(t);
}

std::optional<std::uint32_t> MovingObjects::object_at(const Eigen::Vector3f& point, TimeNs t,
                                                      float margin) const noexcept {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].state(t).contains(point, margin)) return id_of(i);
  }
  return std::nullopt;
}

}  // namespace lrodom::sim
