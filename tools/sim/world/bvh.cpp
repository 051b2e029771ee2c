#include "tools/sim/world/bvh.hpp"

#include <algorithm>
#include <numeric>

namespace lrodom::sim {
namespace {

constexpr int kBins = 12;
constexpr std::size_t kMaxLeafItems = 4;
// SAH cost of one box test relative to one primitive test.
constexpr float kTraversalCost = 0.5f;

// Boxes grow by this much (relative, plus an absolute floor) so rounding in the box test can never
// cull a primitive that its exact intersection test would hit.
Aabb padded(const Aabb& box) noexcept {
  const Eigen::Vector3f pad =
      (box.upper - box.lower).cwiseAbs() * 1e-4f + Eigen::Vector3f::Constant(1e-4f);
  return {box.lower - pad, box.upper + pad};
}

}  // namespace

Bvh::Bvh(std::span<const Aabb> boxes) {
  if (boxes.empty()) return;
  std::vector<Aabb> padded_boxes(boxes.size());
  std::transform(boxes.begin(), boxes.end(), padded_boxes.begin(), padded);
  items_.resize(boxes.size());
  std::iota(items_.begin(), items_.end(), 0u);
  nodes_.reserve(2 * boxes.size());
  nodes_.emplace_back();
  build(0, items_, padded_boxes, 0);
}

void Bvh::build(std::uint32_t index, std::span<std::uint32_t> items, std::span<const Aabb> boxes,
                int depth) {
  Aabb node_box = Aabb::empty();
  Aabb centroids = Aabb::empty();
  for (std::uint32_t item : items) {
    node_box.grow(boxes[item]);
    centroids.grow(boxes[item].center());
  }
  nodes_[index].lower = node_box.lower;
  nodes_[index].upper = node_box.upper;
  const auto make_leaf = [&] {
    nodes_[index].first = static_cast<std::uint32_t>(items.data() - items_.data());
    nodes_[index].count = static_cast<std::uint32_t>(items.size());
  };
  const Eigen::Vector3f extent = centroids.upper - centroids.lower;
  int axis = 0;
  extent.maxCoeff(&axis);
  if (items.size() <= 1 || depth >= kMaxDepth || extent[axis] <= 0.0f) {
    make_leaf();
    return;
  }

  const float scale = static_cast<float>(kBins) / extent[axis];
  const auto bin_of = [&](std::uint32_t item) {
    const float offset = (boxes[item].center()[axis] - centroids.lower[axis]) * scale;
    return std::min(static_cast<int>(offset), kBins - 1);
  };
  std::array<Aabb, kBins> bin_boxes;
  bin_boxes.fill(Aabb::empty());
  std::array<std::size_t, kBins> bin_counts{};
  for (std::uint32_t item : items) {
    const int bin = bin_of(item);
    bin_boxes[bin].grow(boxes[item]);
    ++bin_counts[bin];
  }
  // Sweep from the right to get the cost of every right part, then from the left.
  std::array<float, kBins> right_cost{};
  Aabb right = Aabb::empty();
  std::size_t right_count = 0;
  for (int b = kBins - 1; b > 0; --b) {
    right.grow(bin_boxes[b]);
    right_count += bin_counts[b];
    right_cost[b] = right.half_area() * static_cast<float>(right_count);
  }
  Aabb left = Aabb::empty();
  std::size_t left_count = 0;
  float best_cost = std::numeric_limits<float>::infinity();
  int best_split = 0;
  for (int b = 1; b < kBins; ++b) {
    left.grow(bin_boxes[b - 1]);
    left_count += bin_counts[b - 1];
    if (left_count == 0 || left_count == items.size()) continue;
    const float cost = left.half_area() * static_cast<float>(left_count) + right_cost[b];
    if (cost < best_cost) {
      best_cost = cost;
      best_split = b;
    }
  }
  const float leaf_cost = node_box.half_area() * static_cast<float>(items.size());
  const float split_cost = node_box.half_area() * kTraversalCost + best_cost;
  if (best_split == 0 || (items.size() <= kMaxLeafItems && leaf_cost <= split_cost)) {
    make_leaf();
    return;
  }
  const auto middle = std::partition(items.begin(), items.end(),
                                     [&](std::uint32_t item) { return bin_of(item) < best_split; });
  const auto left_size = static_cast<std::size_t>(middle - items.begin());
  const auto left_child = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[index].first = left_child;
  nodes_[index].count = 0;
  build(left_child, items.first(left_size), boxes, depth + 1);
  build(left_child + 1, items.subspan(left_size), boxes, depth + 1);
}

}  // namespace lrodom::sim
