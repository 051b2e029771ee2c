#pragma once
// The odometry's local map: world-frame points in a voxel hash (iVox- and KISS-ICP-like), in
// memory allocated once, with k-nearest-neighbour queries for the filter's plane fits.
//
// Per scan the odometry queries the k nearest map points of each downsampled scan point, then
// inserts the registered points and evicts the voxels that fell out of the sensor's range.
//
// Policies, each counted in the stats the calls return:
// - Spacing: a point closer than min_point_spacing_m to a point already in its voxel is
//   refused, so a voxel keeps its points spread out over the surface instead of piling them up
//   where the vehicle stands still. Only the point's own voxel is checked (a neighbour check
//   would cost 26 more lookups per insert), so points either side of a voxel face may be
//   closer than the spacing.
// - Full voxel: a voxel holds at most points_per_voxel points; later points are refused. The
//   spacing test comes first, so `rejected_voxel_full` counts only points the map would have
//   kept: a sign that points_per_voxel is too small, not noise.
// - Full map: at max_voxels voxels a point that would need a new voxel is refused (points for
//   existing voxels are still taken) until eviction frees room, and the next evict_far_from()
//   sweeps whatever the vehicle's travel. The map keeps what lies around the vehicle, which is
//   what the filter matches against; evicting the farthest voxel instead would need a search
//   or a heap per insert. Size max_voxels so that a refusal never happens in practice.
// - Eviction: a sweep removes every voxel whose centre is farther than max_distance_m from the
//   vehicle. It reads every voxel key (about 0.2 ms per 100,000 voxels), so it runs only when
//   the vehicle is sweep_travel_m from where the last sweep ran (or on the first call, or
//   after a refusal); between sweeps no voxel is farther than max_distance_m + sweep_travel_m.
//   (A map that stays full with every voxel in range therefore sweeps on every call.)

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "core/lio/voxel_key.hpp"
#include "core/lio/voxel_table.hpp"

namespace lrodom::core {

struct VoxelMapConfig {
  // 1 m, not the 0.5 m of the scan's downsampling: the 27 voxels around a query then cover at
  // least 1 m around it in every direction, room for the filter's 5 neighbours at the
  // map's point spacing; 0.5 m voxels would cover 0.5 m, often fewer than 5 points on a surface.
  float voxel_size_m = 1.0f;
  // Capacity, allocated at construction. The ground alone within 100 m is 31,400 voxels of
  // 1 m^2; walls, vegetation and the eviction lag come on top, and 200,000 leaves room for
  // that several times over. Memory: 12 bytes per point slot (points_per_voxel per voxel, 48 MB
  // at the defaults) plus 16 bytes per hash slot (2^19 slots, 8 MB).
  std::size_t max_voxels = 200000;
  // KISS-ICP's 20. At the default spacing a plane crossing a voxel takes 5 to 7 points and a
  // voxel filled throughout about 12 (simulated random filling), so at the defaults the limit
  // does not bind: it bounds memory and query cost when the spacing is set lower (KISS-ICP's
  // own, voxel_size_m / sqrt(20) = 0.22 m, fills 20).
  std::size_t points_per_voxel = 20;
  // The scan's 0.5 m downsampling: the map then has FAST-LIO2's density (its map filter keeps one
  // point per 0.5 m box), for which the filter's thresholds (5 neighbours within sqrt(5) m)
  // were made. Denser maps put the 5 neighbours closer together, and a plane fitted to points
  // 0.2 m apart tilts more for the same range noise than one fitted to points 0.5 m apart.
  // 0 turns the test off. At most voxel_size_m.
  float min_point_spacing_m = 0.5f;
  // The LiDAR's range (a VLP-16's 100 m): a voxel beyond it cannot be seen from here, so it
  // only matters again when the vehicle returns.
  float max_distance_m = 100.0f;
  // Travel between eviction sweeps. 5 m: once every 0.5 s at 36 km/h, and the map holds at
  // most (105/100)^2 = 1.1 times the voxels within range. 0 sweeps on every call.
  float sweep_travel_m = 5.0f;
  // Voxels visited on each side of the query's voxel, 1..3: 1 is the 3 x 3 x 3 = 27 voxels,
  // 2 the 125. A query is exact within the voxels it visits, which hold every point within
  // knn_reach_voxels * voxel_size_m of the query.
  std::int32_t knn_reach_voxels = 1;
};

inline constexpr std::int32_t kMaxKnnReachVoxels = 3;  // 7 x 7 x 7 = 343 voxels per query

// Throws std::invalid_argument naming the first bad key (voxel_map.<field>), its value and what
// is allowed.
void validate(const VoxelMapConfig& config);

// What one insert() did; every input point is counted in exactly one of the first five fields.
struct MapInsertStats {
  std::uint32_t inserted = 0;
  std::uint32_t rejected_too_close = 0;  // within min_point_spacing_m of a point of its voxel
  std::uint32_t rejected_voxel_full = 0;
  std::uint32_t rejected_map_full = 0;  // needed a new voxel while the map held max_voxels
  std::uint32_t rejected_invalid = 0;   // non-finite, or beyond the +-2^30 voxel index range
  std::uint32_t voxels_created = 0;     // not an outcome of a point: new voxels among `inserted`
};

// What one evict_far_from() did.
struct MapEvictStats {
  bool swept = false;  // false: no sweep was due, or the position was not finite
  std::uint32_t voxels_evicted = 0;
  std::uint32_t points_evicted = 0;
};

struct MapNeighbour {
  Eigen::Vector3f point;
  float distance_sq = 0.0f;
};

class VoxelMap {
 public:
  // Allocates all storage. Throws std::invalid_argument on a bad config (see validate()).
  explicit VoxelMap(const VoxelMapConfig& config);
  VoxelMap(const VoxelMap&) = delete;
  VoxelMap& operator=(const VoxelMap&) = delete;
  VoxelMap(VoxelMap&&) = delete;
  VoxelMap& operator=(VoxelMap&&) = delete;

  // Adds world-frame points under the policies above, in order (so the first of two points
  // too close together is the one kept).
  MapInsertStats insert(std::span<const Eigen::Vector3f> world_points) noexcept;

  // Removes the voxels whose centre is farther than max_distance_m from `position` (a voxel
  // exactly at that distance stays), when a sweep is due (see the policies above). Voxels are
  // visited in storage order, so the result depends only on the calls made.
  MapEvictStats evict_far_from(const Eigen::Vector3f& position) noexcept;

  // Writes the up to min(k, out.size()) nearest points with squared distance <= max_distance_m^2
  // among the points in the (2 reach + 1)^3 voxels around the query's voxel, sorted by
  // (squared distance, x, y, z) ascending, so ties come out the same way on every run and in
  // any storage order. Exact within those voxels. Returns how many it wrote: 0 for k = 0, a
  // non-finite query or a negative or NaN max distance.
  std::size_t knn(const Eigen::Vector3f& query, std::size_t k, float max_distance_m,
                  std::span<MapNeighbour> out) const noexcept;

  // Forgets every voxel (a restart of the odometry in a new world frame); no allocation.
  void clear() noexcept;

  // The points stored in one voxel, in insertion order; empty when it has none.
  std::span<const Eigen::Vector3f> voxel_points(const VoxelKey& key) const noexcept;

  // The key of the voxel holding p; false when p is not finite or too far out (see
  // voxel_key_of()).
  bool key_of(const Eigen::Vector3f& p, VoxelKey& key) const noexcept {
    return voxel_key_of(p, inv_voxel_size_, key);
  }

  std::size_t voxel_count() const noexcept { return table_.size(); }
  std::size_t point_count() const noexcept { return point_count_; }
  // Hash slots: bit_ceil(2 max_voxels).
  std::size_t slot_count() const noexcept { return table_.slot_count(); }
  const VoxelMapConfig& config() const noexcept { return config_; }

 private:
  static constexpr std::size_t kMaxNeighbourhood =
      (2 * kMaxKnnReachVoxels + 1) * (2 * kMaxKnnReachVoxels + 1) * (2 * kMaxKnnReachVoxels + 1);

  Eigen::Vector3f* points_of(std::uint32_t voxel) noexcept {
    return points_.get() + std::size_t{voxel} * config_.points_per_voxel;
  }
  const Eigen::Vector3f* points_of(std::uint32_t voxel) const noexcept {
    return points_.get() + std::size_t{voxel} * config_.points_per_voxel;
  }
  void remove(std::uint32_t voxel) noexcept;

  VoxelMapConfig config_;
  float inv_voxel_size_ = 1.0f;
  float spacing_sq_ = 0.0f;
  VoxelTable table_;  // key -> voxel index; voxels are dense in 0 .. voxel_count() - 1
  std::unique_ptr<VoxelKey[]> keys_;           // per voxel
  std::unique_ptr<std::uint8_t[]> counts_;     // points per voxel
  std::unique_ptr<Eigen::Vector3f[]> points_;  // points_per_voxel slots per voxel
  std::size_t point_count_ = 0;
  // The neighbourhood, nearest voxels first, so that the k-th best distance shrinks early and
  // prunes the farther voxels before their lookup.
  std::array<VoxelKey, kMaxNeighbourhood> offsets_{};
  std::size_t offset_count_ = 0;
  bool swept_ = false;    // a sweep has run
  bool refused_ = false;  // a new voxel was refused since the last sweep
  Eigen::Vector3f last_sweep_position_ = Eigen::Vector3f::Zero();
};

}  // namespace lrodom::core
