#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "tools/sim/world/ray.hpp"

namespace lrodom::sim {

// One undulation of the ground: amplitude * sin(wavenumber_x * x + wavenumber_y * y + phase).
struct HeightWave {
  float amplitude;     // m
  float wavenumber_x;  // rad/m
  float wavenumber_y;  // rad/m
  float phase;         // rad
};

// The ground, z = h(x, y): a tilted plane plus a few low-frequency waves, which gives gentle
// slopes with an analytic height and normal everywhere.
struct HeightField {
  float base_height = 0.0f;  // h(0, 0) without the waves
  float slope_x = 0.0f;      // dh/dx of the plane
  float slope_y = 0.0f;      // dh/dy of the plane
  std::vector<HeightWave> waves;

  float height(float x, float y) const noexcept;
  // Outward (upward) unit normal at (x, y).
  Eigen::Vector3f normal(float x, float y) const noexcept;
};

// The ground march's smallest step; see intersect.
inline constexpr float kMinGroundStep = 0.01f;  // m

// The first crossing of the ray with the ground at a distance in [0, max_distance]; for a ray that
// starts below the ground that is where it comes up. Waves are found by marching in steps that
// cannot jump over the surface (bounded by the height's rate of change along the ray) but are at
// least kMinGroundStep: a crossing shorter than that, the ray only grazing a crest, may be missed.
std::optional<SurfaceHit> intersect(const HeightField& ground, const Ray& ray,
                                    float max_distance) noexcept;

}  // namespace lrodom::sim
