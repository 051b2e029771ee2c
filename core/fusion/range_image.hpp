#pragma once
// A range image of one LiDAR scan: rows are rings, columns are azimuth bins, and each cell keeps
// the nearest range among its returns (0: no return). Rebuilt every scan into storage allocated
// once. The degeneracy detector's line-of-sight rule asks it what the LiDAR saw along the
// direction of a radar point: the surface, something nearer (smoke, an occluder), something
// farther, or nothing.
//
// Why the nearest range per cell: smoke returns early, and a cell that holds both an early smoke
// return and a surface return (dual echo, or two firings in one bin) is a ray the smoke reached
// first; keeping the nearest makes such a cell count as blocked.
//
// Columns come from LidarPoint::azimuth_cdeg (the beam's own azimuth, clockwise from x seen from
// above, as the Velodyne drivers report it), rows from LidarPoint::ring (0 = lowest beam, as the
// drivers number rings after sorting lasers by elevation): no trigonometry per LiDAR point.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "core/common/lidar_point.hpp"

namespace lrodom::core {

inline constexpr std::size_t kMaxLidarRings = 128;

struct RangeImageConfig {
  // Elevation of each ring, indexed by LidarPoint::ring; the first ring_count entries are used.
  // A fixed array rather than a vector: the detector copies its config in noexcept code, and a
  // copy that cannot allocate cannot fail. Default: the VLP-16, whose lasers sorted by elevation
  // (its ring numbers) are -15, -13, ..., +15 deg (by laser id: -15, 1, -13, 3, ...).
  std::array<float, kMaxLidarRings> ring_elevations_deg{-15.0f, -13.0f, -11.0f, -9.0f, -7.0f, -5.0f,
                                                        -3.0f,  -1.0f,  1.0f,   3.0f,  5.0f,  7.0f,
                                                        9.0f,   11.0f,  13.0f,  15.0f};
  std::uint8_t ring_count = 16;  // 1 .. kMaxLidarRings
  // Column width. A VLP-16 fires every 0.2 deg at 10 Hz (0.1 deg at 5 Hz), so a 0.5 deg bin
  // holds 2-5 firings per ring: a single lost ray leaves its cell filled by its neighbours only
  // when they are lost too, which is what smoke does and a dark surface does not.
  float azimuth_bin_deg = 0.5f;
};

// What the cells around one direction hold, against a reference range r.
struct SightCounts {
  std::uint16_t sees = 0;     // |range - r| <= tolerance: the LiDAR saw the point's surface
  std::uint16_t blocked = 0;  // range < r - tolerance: a return before it (smoke, an occluder)
  std::uint16_t beyond = 0;   // range > r + tolerance: the LiDAR looked past it (parallax)
  std::uint16_t empty = 0;    // no return

  // The ring of the window with the highest share sees / (sees + blocked + empty).
  std::uint16_t best_ring_sees = 0;
  std::uint16_t best_ring_counted = 0;

  std::uint16_t against() const noexcept { return static_cast<std::uint16_t>(blocked + empty); }
};

struct RangeImageBuildStats {
  std::uint32_t indexed = 0;
  std::uint32_t dropped_ring = 0;  // ring >= ring_count
  std::uint32_t dropped_non_finite = 0;
};

class RangeImage {
 public:
  // Allocates the image; throws std::invalid_argument naming the key on a ring count outside
  // 1..kMaxLidarRings, a non-finite ring elevation, or an azimuth bin outside (0, 360] deg.
  explicit RangeImage(const RangeImageConfig& config);
  RangeImage(const RangeImage&) = delete;
  RangeImage& operator=(const RangeImage&) = delete;
  RangeImage(RangeImage&&) = delete;
  RangeImage& operator=(RangeImage&&) = delete;

  // Clears the image and enters every point.
  RangeImageBuildStats build(std::span<const LidarPoint> points) noexcept;

  // Classifies the cells around the direction of p (sensor frame) against r = |p|: rings whose
  // elevation is within ring_window_rad of p's, columns whose bin overlaps p's azimuth
  // +- azimuth_window_rad. All zero when no ring is within the window.
  SightCounts look(const Eigen::Vector3f& p, float tolerance_m, float ring_window_rad,
                   float azimuth_window_rad) const noexcept;

  std::size_t rows() const noexcept { return rows_; }
  std::size_t columns() const noexcept { return columns_; }
  // Nearest range of a cell, 0 when it has no return.
  float cell(std::size_t row, std::size_t column) const noexcept {
    return range_[row * columns_ + column];
  }
  // The column of an azimuth in 0.01 deg (clockwise, 0..35999).
  std::size_t column_of(std::uint16_t azimuth_cdeg) const noexcept {
    return static_cast<std::size_t>(azimuth_cdeg % 36000u) * columns_ / 36000u;
  }

 private:
  std::size_t rows_ = 0;
  std::size_t columns_ = 0;
  float columns_per_rad_ = 0.0f;
  std::array<float, kMaxLidarRings> ring_elevation_rad_{};
  std::unique_ptr<float[]> range_;  // rows_ x columns_, row-major
};

}  // namespace lrodom::core
