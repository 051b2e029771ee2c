#pragma once
// The set of moving objects in a scenario, cast against as one.
//
// Primitive ids: object i has id kFirstId + i. The static World numbers its solids from 0 and
// its ground kGroundId (0xFFFFFFFF), so ids in [kFirstId, kFirstId + kMaxObjects) never collide
// with it as long as a world has fewer than 2^31 solids. A LiDAR or radar hit therefore says by
// its id alone whether it is on a moving object (is_moving_id) and which one.
//
// Casting is a linear loop: a scenario has tens of objects, and a BVH would have to be rebuilt
// for every instant, since the boxes move between firings.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "tools/sim/scene/moving_object.hpp"
#include "tools/sim/world/ray.hpp"

namespace lrodom::sim {

struct MovingHit {
  Hit hit;                   // primitive_id is the object's id
  Eigen::Vector3f velocity;  // of the surface point hit, world frame: what the radar's Doppler sees
};

class MovingObjects {
 public:
  static constexpr std::uint32_t kFirstId = 0x8000'0000u;
  static constexpr std::uint32_t kMaxObjects = 1u << 16;

  static constexpr bool is_moving_id(std::uint32_t id) noexcept {
    return id >= kFirstId && id - kFirstId < kMaxObjects;
  }
  static constexpr std::uint32_t id_of(std::size_t index) noexcept {
    return kFirstId + static_cast<std::uint32_t>(index);
  }

  MovingObjects() = default;
  // Throws std::invalid_argument with more than kMaxObjects objects.
  explicit MovingObjects(std::vector<MovingObject> objects);

  // The nearest crossing among the objects as they stand at time t, within max_range. Of equally
  // near hits the lowest id wins, as in World::cast, so results do not depend on float ties.
  std::optional<MovingHit> cast(const Ray& ray, float max_range, TimeNs t) const noexcept;

  // The object's box, velocity and yaw rate at time t; nullopt for an id that is not one of ours.
  std::optional<ObjectState> box_at(std::uint32_t id, TimeNs t) const noexcept;

  // The id of the first object whose box (grown by margin) holds the point at time t: labels a
  // decoded LiDAR point as dynamic by geometry.
  std::optional<std::uint32_t> object_at(const Eigen::Vector3f& point, TimeNs t,
                                         float margin = 0.0f) const noexcept;

  std::span<const MovingObject> objects() const noexcept { return objects_; }

 private:
  std::vector<MovingObject> objects_;
};

}  // namespace lrodom::sim
