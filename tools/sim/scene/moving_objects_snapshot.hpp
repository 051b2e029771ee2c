#pragma once
// The moving objects as they stand around one instant, for casting many rays close to it: the
// firings of one LiDAR packet, the rays of one radar cycle. MovingObjects::cast evaluates every
// object's path for every ray, which costs more than the static world's whole BVH cast; here the
// paths are evaluated once per update and each box is moved to the ray's own time to first
// order (centre + v dt, yaw + yaw rate dt). Over a LiDAR packet (1.3 ms) the neglected
// second-order term is a few micrometres for a car turning on a 5 m radius, far below the
// sensor's 2 mm steps. A bounding sphere per object rejects most rays before the box test.
//
// Each caller owns its snapshot, so threads sharing one MovingObjects do not share state.

#include <optional>
#include <vector>

#include "core/common/time.hpp"
#include "tools/sim/scene/moving_objects.hpp"

namespace lrodom::sim {

class MovingObjectsSnapshot {
 public:
  // The bounding spheres cover the objects' travel over this long either side of the update.
  static constexpr double kMaxSpanS = 0.01;

  // Evaluates every object at time t. Allocates only when the object count grows.
  void update(const MovingObjects& objects, TimeNs t);

  // As MovingObjects::cast for a ray at time t: the nearest box within max_range, the lowest id
  // winning ties, with the velocity of the point hit. Rays within kMaxSpanS of the update use
  // the first-order boxes; a ray further away falls back to MovingObjects::cast, exact and slow.
  std::optional<MovingHit> cast(const Ray& ray, float max_range, TimeNs t) const noexcept;

 private:
  struct Entry {
    ObjectState state;
    Eigen::Vector3f size;
    float radius;  // of the sphere around the box, plus the travel of one update's span
    const Material* material;
  };
  const MovingObjects* objects_ = nullptr;
  std::vector<Entry> entries_;
  TimeNs time_ = 0;
};

}  // namespace lrodom::sim
