#pragma once
// One pedestrian or car that moves along a path at a constant speed, back and forth or round a
// loop, with its heading along the direction of travel.
//
// The path's waypoints are the footprint centre on the ground; the box stands on it (centre at
// half its height above the path) and turns about the vertical only, so it stays upright on
// slopes. Everything is a closed-form function of time, so the LiDAR model can ask for the box
// at each firing's instant and the radar model for the true velocity at each target.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/common/time.hpp"
#include "tools/sim/motion/path.hpp"
#include "tools/sim/world/material.hpp"
#include "tools/sim/world/ray.hpp"
#include "tools/sim/world/shapes.hpp"

namespace lrodom::sim {

using core::TimeNs;

enum class ObjectKind : std::uint8_t { kPedestrian, kCar };

// kBackAndForth walks to the path's end, turns on the spot and walks back. kLoop needs a closed
// path (last waypoint equal to the first) and goes round it again and again.
enum class PathMode : std::uint8_t { kBackAndForth, kLoop };

// Typical sizes (length along the heading, width, height) and speed ranges from issue 4; a
// scenario picks speeds inside them, the class itself accepts any speed >= 0.
inline const Eigen::Vector3d kPedestrianSize{0.5, 0.5, 1.7};
inline const Eigen::Vector3d kCarSize{4.5, 1.8, 1.5};
inline constexpr double kPedestrianMinSpeed = 0.8, kPedestrianMaxSpeed = 1.6;  // m/s
inline constexpr double kCarMinSpeed = 3.0, kCarMaxSpeed = 8.0;                // m/s

struct MovingObjectConfig {
  ObjectKind kind = ObjectKind::kPedestrian;
  std::vector<Eigen::Vector3d> waypoints;  // footprint centre, world frame
  PathMode mode = PathMode::kBackAndForth;
  double speed_mps = 1.2;
  Eigen::Vector3d size = kPedestrianSize;  // length, width, height (m)
  // Where along the route (arclength, m) the object is at reference_ns; on a back-and-forth route
  // values in (L, 2L) are on the way back. Lets several objects share one path out of step.
  double start_offset_m = 0.0;
  TimeNs reference_ns = 0;
  Material material;
};

// The object at one instant.
struct ObjectState {
  OrientedBox box;           // world frame; box x is the heading
  float yaw = 0.0f;          // heading from world x, counter-clockwise (rad)
  Eigen::Vector3f velocity;  // of the box centre, world frame (m/s)
  float yaw_rate = 0.0f;     // rad/s, counter-clockwise; non-zero on bends

  // Velocity of a point rigidly attached to the box (v + omega x r), for the radar's Doppler.
  Eigen::Vector3f point_velocity(const Eigen::Vector3f& point) const noexcept;
  // Whether a point lies inside the box grown by margin on every side (labels decoded points).
  bool contains(const Eigen::Vector3f& point, float margin = 0.0f) const noexcept;
};

class MovingObject {
 public:
  // Throws std::invalid_argument on a bad path (see Path), a negative speed, a non-positive size
  // or a kLoop path that is not closed.
  explicit MovingObject(const MovingObjectConfig& config);

  ObjectState state(TimeNs t) const noexcept;

  // The first crossing of the ray with the box as it stands at time t (the ray is instantaneous).
  std::optional<SurfaceHit> intersect(const Ray& ray, float max_distance, TimeNs t) const noexcept;

  ObjectKind kind() const noexcept { return kind_; }
  const Material& material() const noexcept { return material_; }
  double path_length() const noexcept { return path_.length(); }

 private:
  Path path_;
  ObjectKind kind_;
  PathMode mode_;
  double speed_mps_;
  Eigen::Vector3d size_;
  double start_offset_m_;
  TimeNs reference_ns_;
  Material material_;
};

}  // namespace lrodom::sim
