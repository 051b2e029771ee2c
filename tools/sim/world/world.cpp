#include "tools/sim/world/world.hpp"

#include <algorithm>
#include <utility>

namespace lrodom::sim {
namespace {

std::vector<Aabb> solid_bounds(std::span<const Solid> solids) {
  std::vector<Aabb> boxes(solids.size());
  std::transform(solids.begin(), solids.end(), boxes.begin(),
                 [](const Solid& solid) { return bounds(solid.shape); });
  return boxes;
}

bool nearer(const Hit& a, const Hit& b) noexcept {
  return a.distance < b.distance || (a.distance == b.distance && a.primitive_id < b.primitive_id);
}

Hit make_hit(const SurfaceHit& surface, std::uint32_t id, const Material& material) noexcept {
  return {surface.distance, surface.normal, id, material};
}

// The nearest crossings found so far, sorted, in the caller's buffer. The search limit shrinks to
// the nearest opaque hit (nothing behind it matters) and, once the buffer is full, to its farthest
// entry.
class CrossingList {
 public:
  CrossingList(std::span<Hit> hits, float max_range) : hits_(hits), limit_(max_range) {}

  void add(const Hit& hit) noexcept {
    if (hits_.empty()) return;
    if (size_ == hits_.size()) {
      if (!nearer(hit, hits_[size_ - 1])) return;
      --size_;
    }
    std::size_t i = size_++;
    for (; i > 0 && nearer(hit, hits_[i - 1]); --i) hits_[i] = hits_[i - 1];
    hits_[i] = hit;
    if (hit.material.opaque()) {
      limit_ = hit.distance;
      while (size_ > 0 && hits_[size_ - 1].distance > limit_) --size_;
    }
    if (size_ == hits_.size()) limit_ = std::min(limit_, hits_[size_ - 1].distance);
  }
  const float& limit() const noexcept { return limit_; }
  std::size_t size() const noexcept { return size_; }

 private:
  std::span<Hit> hits_;
  std::size_t size_ = 0;
  float limit_;
};

}  // namespace

World::World(std::optional<Ground> ground, std::vector<Solid> solids)
    : ground_(std::move(ground)), solids_(std::move(solids)), bvh_(solid_bounds(solids_)) {}

std::optional<Hit> World::cast(const Ray& ray, float max_range) const noexcept {
  std::optional<Hit> best;
  float limit = max_range;
  bvh_.traverse(ray, limit, [&](std::uint32_t id) {
    const Solid& solid = solids_[id];
    if (const auto surface = intersect(solid.shape, ray, limit)) {
      const Hit hit = make_hit(*surface, id, solid.material);
      if (!best || nearer(hit, *best)) {
        best = hit;
        limit = hit.distance;
      }
    }
  });
  // The ground last: its march is cut short by the nearest solid.
  if (ground_) {
    if (const auto surface = intersect(ground_->surface, ray, limit)) {
      const Hit hit = make_hit(*surface, kGroundId, ground_->material);
      if (!best || nearer(hit, *best)) best = hit;
    }
  }
  return best;
}

std::size_t World::cast_all(const Ray& ray, float max_range, std::span<Hit> hits) const noexcept {
  CrossingList list(hits, max_range);
  bvh_.traverse(ray, list.limit(), [&](std::uint32_t id) {
    const Solid& solid = solids_[id];
    if (const auto surface = intersect(solid.shape, ray, list.limit())) {
      list.add(make_hit(*surface, id, solid.material));
    }
  });
  if (ground_) {
    if (const auto surface = intersect(ground_->surface, ray, list.limit())) {
      list.add(make_hit(*surface, kGroundId, ground_->material));
    }
  }
  return list.size();
}

}  // namespace lrodom::sim
