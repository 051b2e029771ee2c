#pragma once

#include <Eigen/Core>
#include <limits>

namespace lrodom::sim {

// Axis-aligned bounding box; the BVH's node volume.
struct Aabb {
  Eigen::Vector3f lower;
  Eigen::Vector3f upper;

  static Aabb empty() noexcept {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    return {Eigen::Vector3f::Constant(kInf), Eigen::Vector3f::Constant(-kInf)};
  }
  void grow(const Aabb& other) noexcept {
    lower = lower.cwiseMin(other.lower);
    upper = upper.cwiseMax(other.upper);
  }
  void grow(const Eigen::Vector3f& point) noexcept {
    lower = lower.cwiseMin(point);
    upper = upper.cwiseMax(point);
  }
  Eigen::Vector3f center() const noexcept { return 0.5f * (lower + upper); }
  // Half the surface area: proportional to the chance a random ray hits the box, which is all the
  // SAH needs.
  float half_area() const noexcept {
    const Eigen::Vector3f e = (upper - lower).cwiseMax(0.0f);
    return e.x() * e.y() + e.y() * e.z() + e.z() * e.x();
  }
};

}  // namespace lrodom::sim
