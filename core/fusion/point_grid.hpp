#pragma once
// A hashed voxel grid over one LiDAR scan, rebuilt every scan into storage allocated once.
//
// Why a grid and not a KD-tree: the queries here have a fixed radius (1 m) that is known when
// the grid is built, so with cells as large as the radius a query visits at most 3 cells per
// axis and the build is one counting sort of point indices by cell hash: O(n), no allocation,
// no recursion, and the sorted copy of the points is contiguous per cell.
//
// Cells are hashed into a fixed number of buckets, so two cells may share a bucket. Each stored
// point keeps its exact cell key, and a query skips points whose key is not the cell it visits:
// collisions cost time, never a wrong or duplicated answer.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "core/common/lidar_point.hpp"

namespace lrodom::core {

// Which coordinates the grid's cells divide. kXyz: 3-D cells; both queries work (a 2-D query
// visits the column of cells between the lowest and the highest point). kXy: z is ignored, one
// cell per xy column; only 2-D queries work.
enum class GridPlane : std::uint8_t { kXyz, kXy };

struct PointGridConfig {
  std::size_t point_capacity = 60000;   // points indexed per build; more are dropped and counted
  std::size_t bucket_count = 1u << 16;  // rounded up to a power of two
  float cell_size_m = 1.0f;             // should be >= the query radius (3 cells per axis)
};

// What one build did.
struct GridBuildStats {
  std::uint32_t indexed = 0;           // points stored
  std::uint32_t dropped_overflow = 0;  // points past point_capacity (the tail of the span)
  std::uint32_t dropped_non_finite = 0;
};

struct GridNeighbour {
  std::uint32_t index = 0;  // into the span given to build()
  float distance_sq = 0.0f;
};

class PointGrid {
 public:
  // Allocates all storage; throws std::invalid_argument on a zero capacity or a cell size that
  // is not positive (configuration time only).
  explicit PointGrid(const PointGridConfig& config);
  PointGrid(const PointGrid&) = delete;
  PointGrid& operator=(const PointGrid&) = delete;
  PointGrid(PointGrid&&) = delete;
  PointGrid& operator=(PointGrid&&) = delete;

  // Indexes points[0 .. min(size, point_capacity)). Indices returned by the queries refer to
  // this span, which the grid does not keep (it stores its own copy of the coordinates).
  GridBuildStats build(std::span<const LidarPoint> points, GridPlane plane) noexcept;

  // 3-D nearest indexed point with distance < radius (strict). Ties go to the lowest index, so
  // the answer is the same as a brute-force scan. False when none, or when the grid was built
  // with GridPlane::kXy.
  bool nearest_within(const Eigen::Vector3f& q, float radius, GridNeighbour& out) const noexcept;

  // Calls f(index, offset) for every indexed point whose xy distance to q is < radius (strict),
  // each exactly once, offset = point_xy - q, whatever the plane. Order: by cell, then by index
  // within a cell. On a kXyz grid the query costs (cells spanned in z) times more lookups: a
  // VLP-16 scan spans about 15 one-metre cells in z, cheaper than a second grid built per scan.
  template <typename F>
  void for_each_within_xy(const Eigen::Vector2f& q, float radius, F&& f) const noexcept;

  GridPlane plane() const noexcept { return plane_; }
  std::size_t size() const noexcept { return size_; }
  const PointGridConfig& config() const noexcept { return config_; }

 private:
  struct CellRange {
    std::int32_t lo[3];
    std::int32_t hi[3];
  };
  static std::uint64_t cell_key(std::int32_t ix, std::int32_t iy, std::int32_t iz) noexcept;
  std::uint32_t bucket_of(std::uint64_t key) const noexcept;
  std::int32_t cell_coord(float v) const noexcept;
  CellRange range_around(const Eigen::Vector3f& q, float radius, bool planar) const noexcept;

  PointGridConfig config_;
  float inv_cell_ = 1.0f;
  std::uint32_t bucket_mask_ = 0;
  // One stored point: what a query reads, together in one 24-byte record, so that the build's
  // scatter writes and a query's scan touch one place per point.
  struct Entry {
    Eigen::Vector3f xyz;
    std::uint32_t index;  // in the build span
    std::uint64_t key;    // exact cell key
  };

  std::unique_ptr<std::uint32_t[]> bucket_start_;  // bucket_count + 1 prefix sums
  std::unique_ptr<std::uint64_t[]> point_key_;     // per input point, build scratch
  std::unique_ptr<Entry[]> entries_;               // points in bucket order
  std::size_t size_ = 0;
  GridPlane plane_ = GridPlane::kXyz;
  std::int32_t z_lo_ = 0;  // z cells spanned by the points (0, 0 on a kXy grid)
  std::int32_t z_hi_ = 0;
};

template <typename F>
void PointGrid::for_each_within_xy(const Eigen::Vector2f& q, float radius, F&& f) const noexcept {
  if (size_ == 0 || !(radius > 0.0f)) return;
  const float r_sq = radius * radius;
  const CellRange range = range_around(Eigen::Vector3f{q.x(), q.y(), 0.0f}, radius, true);
  for (std::int32_t ix = range.lo[0]; ix <= range.hi[0]; ++ix) {
    for (std::int32_t iy = range.lo[1]; iy <= range.hi[1]; ++iy) {
      for (std::int32_t iz = z_lo_; iz <= z_hi_; ++iz) {
        const std::uint64_t key = cell_key(ix, iy, iz);
        const std::uint32_t b = bucket_of(key);
        for (std::uint32_t k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
          const Entry& e = entries_[k];
          if (e.key != key) continue;  // another cell hashed into this bucket
          const Eigen::Vector2f d = e.xyz.head<2>() - q;
          if (d.squaredNorm() < r_sq) f(e.index, d);
        }
      }
    }
  }
}

}  // namespace lrodom::core
