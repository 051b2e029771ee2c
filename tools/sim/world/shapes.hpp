#pragma once

#include <Eigen/Core>
#include <optional>
#include <variant>

#include "tools/sim/world/aabb.hpp"
#include "tools/sim/world/ray.hpp"

namespace lrodom::sim {

// A box turned about the vertical axis: buildings, walls, parked cars, kerbs. Make one with
// make_box so that the rotation's cosine and sine are computed once, not per ray.
struct OrientedBox {
  Eigen::Vector3f center;
  Eigen::Vector3f half_size;  // along the box's own x, y and z
  float cos_yaw;
  float sin_yaw;
};

// size: full length (box x), width (box y) and height; yaw: box x from world x, counter-clockwise
// seen from above (radians).
OrientedBox make_box(const Eigen::Vector3f& center, const Eigen::Vector3f& size,
                     float yaw) noexcept;

// A vertical, capped cylinder: poles, tree trunks, bollards.
struct Cylinder {
  Eigen::Vector3f base;  // centre of the bottom cap
  float radius;
  float height;
};

// An axis-aligned ellipsoid: tree crowns and bushes.
struct Ellipsoid {
  Eigen::Vector3f center;
  Eigen::Vector3f radii;
};

using Shape = std::variant<OrientedBox, Cylinder, Ellipsoid>;

// Each returns the first crossing of the ray with the shape's surface at a distance in
// [0, max_distance]: the entry point, or the exit point for a ray that starts inside. A ray that
// only touches an edge or is tangent counts as a hit.
std::optional<SurfaceHit> intersect(const OrientedBox& box, const Ray& ray,
                                    float max_distance) noexcept;
std::optional<SurfaceHit> intersect(const Cylinder& cylinder, const Ray& ray,
                                    float max_distance) noexcept;
std::optional<SurfaceHit> intersect(const Ellipsoid& ellipsoid, const Ray& ray,
                                    float max_distance) noexcept;
std::optional<SurfaceHit> intersect(const Shape& shape, const Ray& ray,
                                    float max_distance) noexcept;

Aabb bounds(const Shape& shape) noexcept;

}  // namespace lrodom::sim
