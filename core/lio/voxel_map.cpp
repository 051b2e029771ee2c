#include "core/lio/voxel_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <tuple>

namespace lrodom::core {

namespace {

[[noreturn]] void reject(const char* field, double value, const char* allowed) {
  char text[256];
  std::snprintf(text, sizeof text, "voxel_map.%s: %g is %s", field, value, allowed);
  throw std::invalid_argument(text);
}

void require(bool ok, const char* field, double value, const char* allowed) {
  if (!ok) reject(field, value, allowed);
}

// Orders neighbours by squared distance, then by x, y, z: a total order on distinct points, so
// the k kept and their order do not depend on which voxel or slot was read first.
bool before(const MapNeighbour& a, const MapNeighbour& b) noexcept {
  if (a.distance_sq != b.distance_sq) return a.distance_sq < b.distance_sq;
  return std::tie(a.point.x(), a.point.y(), a.point.z()) <
         std::tie(b.point.x(), b.point.y(), b.point.z());
}

// Relative size of the pruning pad: float rounding moves a point against its voxel's computed
// box by about 2e-7 times its coordinates' magnitude; 1e-5 leaves a wide margin and costs
// nothing measurable (a pruned voxel has to be farther than the k-th best by that much).
constexpr float kPadPerMetre = 1e-5f;

}  // namespace

void validate(const VoxelMapConfig& c) {
  require(std::isfinite(c.voxel_size_m) && c.voxel_size_m > 0.0f, "voxel_size_m", c.voxel_size_m,
          "not a size (finite, > 0 m)");
  require(c.max_voxels >= 1 && c.max_voxels <= VoxelTable::kMaxCapacity, "max_voxels",
          static_cast<double>(c.max_voxels), "not a capacity (1..2^30)");
  require(c.points_per_voxel >= 1 && c.points_per_voxel <= 255, "points_per_voxel",
          static_cast<double>(c.points_per_voxel), "outside 1..255");
  require(c.min_point_spacing_m >= 0.0f && c.min_point_spacing_m <= c.voxel_size_m,
          "min_point_spacing_m", c.min_point_spacing_m,
          "outside [0, voxel_size_m] (0 turns the test off)");
  require(std::isfinite(c.max_distance_m) && c.max_distance_m > 0.0f, "max_distance_m",
          c.max_distance_m, "not a distance (finite, > 0 m)");
  require(std::isfinite(c.sweep_travel_m) && c.sweep_travel_m >= 0.0f, "sweep_travel_m",
          c.sweep_travel_m, "not a distance (finite, >= 0 m; 0 sweeps on every call)");
  require(c.knn_reach_voxels >= 1 && c.knn_reach_voxels <= kMaxKnnReachVoxels, "knn_reach_voxels",
          c.knn_reach_voxels, "outside 1..3");
}

namespace {
const VoxelMapConfig& validated(const VoxelMapConfig& c) {
  validate(c);
  return c;
}
}  // namespace

VoxelMap::VoxelMap(const VoxelMapConfig& config)
    : config_(validated(config)),
      inv_voxel_size_(1.0f / config.voxel_size_m),
      spacing_sq_(config.min_point_spacing_m * config.min_point_spacing_m),
      table_(config.max_voxels),
      keys_(std::make_unique<VoxelKey[]>(config.max_voxels)),
      counts_(std::make_unique<std::uint8_t[]>(config.max_voxels)),
      points_(std::make_unique<Eigen::Vector3f[]>(config.max_voxels * config.points_per_voxel)) {
  const std::int32_t r = config.knn_reach_voxels;
  for (std::int32_t x = -r; x <= r; ++x) {
    for (std::int32_t y = -r; y <= r; ++y) {
      for (std::int32_t z = -r; z <= r; ++z) offsets_[offset_count_++] = VoxelKey{x, y, z};
    }
  }
  const auto norm_sq = [](const VoxelKey& o) { return o.x * o.x + o.y * o.y + o.z * o.z; };
  std::stable_sort(offsets_.begin(), offsets_.begin() + offset_count_,
                   [&](const VoxelKey& a, const VoxelKey& b) { return norm_sq(a) < norm_sq(b); });
  // Written once here, so every page is resident from the start: the map's memory does not
  // grow (page by page, on first touch) as it fills.
  std::fill_n(points_.get(), config_.max_voxels * config_.points_per_voxel,
              Eigen::Vector3f::Zero());
}

MapInsertStats VoxelMap::insert(std::span<const Eigen::Vector3f> world_points) noexcept {
  MapInsertStats stats;
  const std::size_t per_voxel = config_.points_per_voxel;
  for (const Eigen::Vector3f& p : world_points) {
    VoxelKey key;
    if (!key_of(p, key)) {
      ++stats.rejected_invalid;
      continue;
    }
    // A new voxel takes the next dense index.
    const VoxelTable::Inserted slot = table_.insert(key, static_cast<std::uint32_t>(table_.size()));
    if (slot.value == VoxelTable::kNone) {
      ++stats.rejected_map_full;
      refused_ = true;
      continue;
    }
    if (slot.added) {
      keys_[slot.value] = key;
      counts_[slot.value] = 0;
      ++stats.voxels_created;
    }
    Eigen::Vector3f* pts = points_of(slot.value);
    const std::size_t n = counts_[slot.value];
    const bool too_close = std::any_of(pts, pts + n, [&](const Eigen::Vector3f& q) {
      return (q - p).squaredNorm() < spacing_sq_;
    });
    if (too_close) {
      ++stats.rejected_too_close;
    } else if (n == per_voxel) {
      ++stats.rejected_voxel_full;
    } else {
      pts[n] = p;
      counts_[slot.value] = static_cast<std::uint8_t>(n + 1);
      ++point_count_;
      ++stats.inserted;
    }
  }
  return stats;
}

MapEvictStats VoxelMap::evict_far_from(const Eigen::Vector3f& position) noexcept {
  MapEvictStats stats;
  if (!position.allFinite()) return stats;
  const float travel = config_.sweep_travel_m;
  const bool due =
      !swept_ || refused_ || (position - last_sweep_position_).squaredNorm() >= travel * travel;
  if (!due) return stats;
  stats.swept = true;
  swept_ = true;
  refused_ = false;
  last_sweep_position_ = position;
  const float max_sq = config_.max_distance_m * config_.max_distance_m;
  const float size = config_.voxel_size_m;
  // remove() moves the last voxel into the freed index, so v is looked at again.
  for (std::uint32_t v = 0; v < table_.size();) {
    const VoxelKey& k = keys_[v];
    const Eigen::Vector3f centre{(static_cast<float>(k.x) + 0.5f) * size,
                                 (static_cast<float>(k.y) + 0.5f) * size,
                                 (static_cast<float>(k.z) + 0.5f) * size};
    if ((centre - position).squaredNorm() > max_sq) {
      ++stats.voxels_evicted;
      stats.points_evicted += counts_[v];
      remove(v);
    } else {
      ++v;
    }
  }
  return stats;
}

void VoxelMap::clear() noexcept {
  table_.clear();
  point_count_ = 0;
  swept_ = false;
  refused_ = false;
}

void VoxelMap::remove(std::uint32_t voxel) noexcept {
  table_.erase(keys_[voxel]);
  point_count_ -= counts_[voxel];
  // Keep the voxels dense: the last one moves into the hole.
  const auto last = static_cast<std::uint32_t>(table_.size());
  if (voxel == last) return;
  keys_[voxel] = keys_[last];
  counts_[voxel] = counts_[last];
  std::copy_n(points_of(last), counts_[last], points_of(voxel));
  table_.assign(keys_[voxel], voxel);
}

std::size_t VoxelMap::knn(const Eigen::Vector3f& query, std::size_t k, float max_distance_m,
                          std::span<MapNeighbour> out) const noexcept {
  k = std::min(k, out.size());
  VoxelKey centre;
  if (k == 0 || !(max_distance_m >= 0.0f) || !key_of(query, centre)) return 0;
  const std::int32_t reach = config_.knn_reach_voxels;
  // gap_sq[a][o + reach]: the squared distance along axis a from the query to the slab of
  // voxels at offset o, so that a lower bound on the distance to any point of a voxel is the
  // sum of three entries. Each gap is shrunk by `pad`, so that float rounding (of the slab's
  // faces, of the points' keys) never puts a stored point nearer than its bound.
  const float size = config_.voxel_size_m;
  const float pad = kPadPerMetre * (query.cwiseAbs().maxCoeff() + size);
  const std::int32_t index[3] = {centre.x, centre.y, centre.z};
  float gap_sq[3][2 * kMaxKnnReachVoxels + 1];
  for (int a = 0; a < 3; ++a) {
    for (std::int32_t o = -reach; o <= reach; ++o) {
      const float lo = static_cast<float>(index[a] + o) * size;
      const float gap = std::max({lo - query[a], query[a] - (lo + size), 0.0f});
      const float shrunk = std::max(gap - pad, 0.0f);
      gap_sq[a][o + reach] = shrunk * shrunk;
    }
  }
  // Candidates farther than this cannot enter: the max distance, then the k-th best so far.
  float bound = max_distance_m * max_distance_m;
  std::size_t n = 0;
  for (std::size_t i = 0; i < offset_count_; ++i) {
    const VoxelKey& o = offsets_[i];
    const float box_sq = gap_sq[0][o.x + reach] + gap_sq[1][o.y + reach] + gap_sq[2][o.z + reach];
    // Strictly farther only: a point at exactly the bound may still win its tie on x, y, z.
    if (box_sq > bound) continue;
    const std::uint32_t v = table_.find(VoxelKey{centre.x + o.x, centre.y + o.y, centre.z + o.z});
    if (v == VoxelTable::kNone) continue;
    const Eigen::Vector3f* pts = points_of(v);
    for (std::size_t p = 0; p < counts_[v]; ++p) {
      const MapNeighbour candidate{pts[p], (pts[p] - query).squaredNorm()};
      if (candidate.distance_sq > bound) continue;
      if (n == k) {
        if (!before(candidate, out[k - 1])) continue;
      } else {
        ++n;
      }
      // Insertion into the sorted prefix out[0, n): its last entry is free or being dropped.
      std::size_t j = n - 1;
      for (; j > 0 && before(candidate, out[j - 1]); --j) out[j] = out[j - 1];
      out[j] = candidate;
      if (n == k) bound = out[k - 1].distance_sq;
    }
  }
  return n;
}

std::span<const Eigen::Vector3f> VoxelMap::voxel_points(const VoxelKey& key) const noexcept {
  const std::uint32_t v = table_.find(key);
  if (v == VoxelTable::kNone) return {};
  return {points_of(v), counts_[v]};
}

}  // namespace lrodom::core
