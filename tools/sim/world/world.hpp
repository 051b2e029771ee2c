#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "tools/sim/world/bvh.hpp"
#include "tools/sim/world/height_field.hpp"
#include "tools/sim/world/material.hpp"
#include "tools/sim/world/ray.hpp"
#include "tools/sim/world/shapes.hpp"

namespace lrodom::sim {

struct Ground {
  HeightField surface;
  Material material;
};

struct Solid {
  Shape shape;
  Material material;
};

// The static world: an optional ground and solids, immutable once built. Solid i has primitive id
// i; the ground has kGroundId. Casting allocates nothing and is safe from several threads.
class World {
 public:
  static constexpr std::uint32_t kGroundId = std::numeric_limits<std::uint32_t>::max();

  World(std::optional<Ground> ground, std::vector<Solid> solids);

  // The nearest surface crossing within max_range. Each primitive's crossing is its entry point,
  // or its exit point for a ray that starts inside it. Of equally near hits, the lowest id wins.
  std::optional<Hit> cast(const Ray& ray, float max_range) const noexcept;

  // Every primitive's crossing within max_range up to and including the nearest opaque one,
  // nearest first (ties by id), so that a LiDAR model can let the ray pass vegetation by chance.
  // Keeps the hits.size() nearest and returns how many it wrote.
  std::size_t cast_all(const Ray& ray, float max_range, std::span<Hit> hits) const noexcept;

  const std::optional<Ground>& ground() const noexcept { return ground_; }
  std::span<const Solid> solids() const noexcept { return solids_; }

 private:
  std::optional<Ground> ground_;
  std::vector<Solid> solids_;
  Bvh bvh_;
};

}  // namespace lrodom::sim
