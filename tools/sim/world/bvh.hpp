#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "tools/sim/world/aabb.hpp"
#include "tools/sim/world/ray.hpp"

namespace lrodom::sim {

// Bounding volume hierarchy over item boxes, built once with binned SAH. Traversal is front to
// back and uses a fixed stack, so casting allocates nothing.
class Bvh {
 public:
  // The build stops splitting at this depth, so the traversal stack below can never overflow.
  static constexpr int kMaxDepth = 48;

  Bvh() = default;
  // Item i of the traversal is the box at index i here.
  explicit Bvh(std::span<const Aabb> boxes);

  // Calls visit(item) for every item whose box the ray enters within max_distance, nearer boxes
  // first. visit may shrink max_distance (a nearer hit found), which prunes what is left.
  template <typename Visit>
  void traverse(const Ray& ray, const float& max_distance, Visit&& visit) const noexcept;

 private:
  struct Node {
    Eigen::Vector3f lower;
    std::uint32_t first;  // leaf: first index into items_; interior: left child (right follows)
    Eigen::Vector3f upper;
    std::uint32_t count;  // leaf: number of items; 0 for an interior node
  };
  struct Pending {
    std::uint32_t node;
    float entry;
  };

  // Fills node index (already allocated) for items, a part of items_.
  void build(std::uint32_t index, std::span<std::uint32_t> items, std::span<const Aabb> boxes,
             int depth);
  static float entry(const Node& node, const Eigen::Vector3f& origin,
                     const Eigen::Vector3f& inv_direction, float max_distance) noexcept;

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> items_;
};

// Slab test written out per axis: this is the innermost loop of every cast.
__attribute__((always_inline)) inline float Bvh::entry(const Node& node,
                                                       const Eigen::Vector3f& origin,
                                                       const Eigen::Vector3f& inv_direction,
                                                       float max_distance) noexcept {
  float t_in = 0.0f;
  float t_out = max_distance;
  for (int i = 0; i < 3; ++i) {
    const float t0 = (node.lower[i] - origin[i]) * inv_direction[i];
    const float t1 = (node.upper[i] - origin[i]) * inv_direction[i];
    t_in = std::max(t_in, std::min(t0, t1));
    t_out = std::min(t_out, std::max(t0, t1));
  }
  return t_in <= t_out ? t_in : std::numeric_limits<float>::infinity();
}

template <typename Visit>
void Bvh::traverse(const Ray& ray, const float& max_distance, Visit&& visit) const noexcept {
  if (nodes_.empty()) return;
  // A zero direction component becomes a huge finite inverse rather than infinity, so that a
  // ray lying in a box face gives 0 * huge = 0 instead of 0 * inf = NaN.
  constexpr float kHuge = 1e30f;
  Eigen::Vector3f inv;
  for (int i = 0; i < 3; ++i) {
    const float d = ray.direction[i];
    inv[i] = std::abs(d) > 1.0f / kHuge ? 1.0f / d : std::copysign(kHuge, d);
  }
  std::array<Pending, kMaxDepth + 1> stack;
  std::size_t size = 0;
  const float root_entry = entry(nodes_[0], ray.origin, inv, max_distance);
  if (root_entry > max_distance) return;
  stack[size++] = {0, root_entry};
  while (size > 0) {
    const Pending pending = stack[--size];
    if (pending.entry > max_distance) continue;
    const Node* node = &nodes_[pending.node];
    // Descend towards the nearer child, leaving the farther one on the stack.
    while (node->count == 0) {
      const std::uint32_t left = node->first;
      float t_left = entry(nodes_[left], ray.origin, inv, max_distance);
      float t_right = entry(nodes_[left + 1], ray.origin, inv, max_distance);
      std::uint32_t near = left;
      std::uint32_t far = left + 1;
      if (t_right < t_left) {
        std::swap(t_left, t_right);
        std::swap(near, far);
      }
      if (t_left > max_distance) break;
      if (t_right <= max_distance) stack[size++] = {far, t_right};
      node = &nodes_[near];
    }
    if (node->count == 0) continue;
    for (std::uint32_t i = node->first; i < node->first + node->count; ++i) visit(items_[i]);
  }
}

}  // namespace lrodom::sim
