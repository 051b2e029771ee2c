#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "tools/sim/world/material.hpp"

namespace lrodom::sim {

// A half-line in the world frame (x forward, y left, z up; metres). The direction must be unit
// length, so that ray parameters are distances.
struct Ray {
  Eigen::Vector3f origin;
  Eigen::Vector3f direction;
};

// Where a ray meets one primitive's surface. The normal is the outward unit normal, so a ray that
// starts inside a solid and hits it on the way out has dot(direction, normal) > 0.
struct SurfaceHit {
  float distance;
  Eigen::Vector3f normal;
};

// A surface hit in a world: which primitive and what it is made of.
struct Hit {
  float distance;
  Eigen::Vector3f normal;
  std::uint32_t primitive_id;
  Material material;
};

}  // namespace lrodom::sim
