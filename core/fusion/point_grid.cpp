#include "core/fusion/point_grid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace lrodom::core {

namespace {
// 21 bits per axis in the 64-bit key: +-2^20 cells, +-1,000 km at 1 m cells. Coordinates past
// that are clamped; clamping is monotone, so points within a query's radius still fall in the
// cells the query visits.
constexpr std::int32_t kCellLimit = (1 << 20) - 1;
constexpr std::uint64_t kAxisMask = (std::uint64_t{1} << 21) - 1;
// Widens a query's cell range a hair so float rounding at a cell border never hides a point
// the exact distance test accepts; it costs an extra cell only at borders.
constexpr float kRangePad = 1.0001f;
// A key no cell has (cell keys use 63 bits).
constexpr std::uint64_t kNoCell = ~std::uint64_t{0};
}  // namespace

PointGrid::PointGrid(const PointGridConfig& config) : config_(config) {
  if (config.point_capacity == 0 || config.point_capacity > 0xFFFFFFFFu) {
    throw std::invalid_argument("point grid: point_capacity must be in 1..2^32-1");
  }
  if (!(config.cell_size_m > 0.0f) || !std::isfinite(config.cell_size_m)) {
    throw std::invalid_argument("point grid: cell_size_m must be > 0");
  }
  const std::size_t buckets = std::bit_ceil(std::max<std::size_t>(config.bucket_count, 1));
  if (buckets > (std::size_t{1} << 31)) {
    throw std::invalid_argument("point grid: bucket_count too large");
  }
  config_.bucket_count = buckets;
  inv_cell_ = 1.0f / config.cell_size_m;
  bucket_mask_ = static_cast<std::uint32_t>(buckets - 1);
  bucket_start_ = std::make_unique<std::uint32_t[]>(buckets + 1);
  point_key_ = std::make_unique<std::uint64_t[]>(config.point_capacity);
  entries_ = std::make_unique<Entry[]>(config.point_capacity);
}

std::uint64_t PointGrid::cell_key(std::int32_t ix, std::int32_t iy, std::int32_t iz) noexcept {
  const auto u = [](std::int32_t v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(v) + kCellLimit + 1) & kAxisMask;
  };
  return u(ix) | (u(iy) << 21) | (u(iz) << 42);
}

std::uint32_t PointGrid::bucket_of(std::uint64_t key) const noexcept {
  // Fibonacci hashing: the high bits of key * 2^64/phi spread neighbouring cells apart.
  const std::uint64_t h = key * 0x9E3779B97F4A7C15ull;
  return static_cast<std::uint32_t>(h >> 32) & bucket_mask_;
}

std::int32_t PointGrid::cell_coord(float v) const noexcept {
  const float c = std::floor(v * inv_cell_);
  if (c <= static_cast<float>(-kCellLimit)) return -kCellLimit;
  if (c >= static_cast<float>(kCellLimit)) return kCellLimit;
  return static_cast<std::int32_t>(c);
}

PointGrid::CellRange PointGrid::range_around(const Eigen::Vector3f& q, float radius,
                                             bool planar) const noexcept {
  const float r = radius * kRangePad;
  CellRange range{};
  for (int a = 0; a < 3; ++a) {
    range.lo[a] = cell_coord(q[a] - r);
    range.hi[a] = cell_coord(q[a] + r);
  }
  if (planar) range.lo[2] = range.hi[2] = 0;
  return range;
}

GridBuildStats PointGrid::build(std::span<const LidarPoint> points, GridPlane plane) noexcept {
  GridBuildStats stats;
  plane_ = plane;
  const std::size_t n = std::min(points.size(), config_.point_capacity);
  stats.dropped_overflow = static_cast<std::uint32_t>(points.size() - n);

  const std::size_t buckets = config_.bucket_count;
  std::fill_n(bucket_start_.get(), buckets + 1, 0u);
  // Pass 1: each point's cell key (kept for pass 2), its bucket counted into
  // bucket_start_[b + 1]. Non-finite points get a key no cell has and are left out.
  std::int32_t z_lo = kCellLimit;
  std::int32_t z_hi = -kCellLimit;
  for (std::size_t i = 0; i < n; ++i) {
    const LidarPoint& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      point_key_[i] = kNoCell;
      ++stats.dropped_non_finite;
      continue;
    }
    const std::int32_t iz = plane == GridPlane::kXy ? 0 : cell_coord(p.z);
    z_lo = std::min(z_lo, iz);
    z_hi = std::max(z_hi, iz);
    const std::uint64_t key = cell_key(cell_coord(p.x), cell_coord(p.y), iz);
    point_key_[i] = key;
    ++bucket_start_[bucket_of(key) + 1];
  }
  z_lo_ = z_lo <= z_hi ? z_lo : 0;
  z_hi_ = z_lo <= z_hi ? z_hi : 0;
  // Prefix sums: bucket_start_[b] is where bucket b begins.
  for (std::size_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
  // Pass 2: scatter. bucket_start_[b] is used as bucket b's write cursor and so ends as the
  // start of bucket b + 1; the shift below puts the starts back.
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t key = point_key_[i];
    if (key == kNoCell) continue;
    const LidarPoint& p = points[i];
    entries_[bucket_start_[bucket_of(key)]++] =
        Entry{Eigen::Vector3f{p.x, p.y, p.z}, static_cast<std::uint32_t>(i), key};
  }
  for (std::size_t b = buckets; b > 0; --b) bucket_start_[b] = bucket_start_[b - 1];
  bucket_start_[0] = 0;

  size_ = n - stats.dropped_non_finite;
  stats.indexed = static_cast<std::uint32_t>(size_);
  return stats;
}

bool PointGrid::nearest_within(const Eigen::Vector3f& q, float radius,
                               GridNeighbour& out) const noexcept {
  if (plane_ != GridPlane::kXyz || size_ == 0 || !(radius > 0.0f)) return false;
  float best = radius * radius;
  std::uint32_t best_index = 0;
  bool found = false;
  const CellRange range = range_around(q, radius, false);
  for (std::int32_t ix = range.lo[0]; ix <= range.hi[0]; ++ix) {
    for (std::int32_t iy = range.lo[1]; iy <= range.hi[1]; ++iy) {
      for (std::int32_t iz = range.lo[2]; iz <= range.hi[2]; ++iz) {
        const std::uint64_t key = cell_key(ix, iy, iz);
        const std::uint32_t b = bucket_of(key);
        for (std::uint32_t k = bucket_start_[b]; k < bucket_start_[b + 1]; ++k) {
          const Entry& e = entries_[k];
          if (e.key != key) continue;
          const float d = (e.xyz - q).squaredNorm();
          // Strictly inside the radius; among equals, the lowest index (as brute force).
          if (d < best || (found && d == best && e.index < best_index)) {
            best = d;
            best_index = e.index;
            found = true;
          }
        }
      }
    }
  }
  if (found) out = GridNeighbour{best_index, best};
  return found;
}

}  // namespace lrodom::core
