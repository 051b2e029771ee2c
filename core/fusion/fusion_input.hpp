#pragma once
// What the input selector hands the odometry for one LiDAR scan: the chosen points, each tagged
// with its source and noise, the decision, the radar's ego-velocity and the statistics. Storage
// is allocated once at construction and refilled every scan; like LidarScan it is neither
// copyable nor movable, so it can never hand over (and so free or allocate) its buffers on a
// real-time path.

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>

#include "core/common/lidar_point.hpp"
#include "core/common/time.hpp"
#include "core/fusion/degeneracy_result.hpp"
#include "core/radar/ego_velocity.hpp"

namespace lrodom::core {

// kLidar: LiDAR points only (after dynamic removal). kRadar: radar static points only, the
// LiDAR judged blinded. kHybrid: LiDAR points outside the degraded sectors plus the radar
// static points inside them (sector mode).
enum class FusionMode : std::uint8_t { kLidar, kRadar, kHybrid };

enum class PointSource : std::uint8_t { kLidar, kRadar };

struct FusionPoint {
  Eigen::Vector3f position;  // LiDAR frame. LiDAR points: as measured, not yet deskewed.
                             // Radar points: already moved to the LiDAR frame at scan end.
  float intensity;           // LiDAR: reflectivity 0..255; radar: SNR in dB
  PointSource source;
  // LiDAR: firing time minus the scan's start, for deskew. Radar: the radar cycle's time minus
  // the scan's start, for reference only: the position is already motion-compensated to the
  // scan's end, so deskew must not move radar points again.
  std::int32_t time_offset_ns;
  // Radar: the point's own covariance in the LiDAR frame (m^2). LiDAR: zero, meaning "the
  // odometry's LiDAR measurement noise".
  Eigen::Matrix3f covariance;
};

// A LiDAR point as the odometry takes it: as measured, with its firing offset (clamped to the
// field's range; a scan lasts a tenth of a second).
inline FusionPoint lidar_fusion_point(const LidarPoint& p) noexcept {
  FusionPoint fp;
  fp.position = Eigen::Vector3f{p.x, p.y, p.z};
  fp.intensity = p.intensity;
  fp.source = PointSource::kLidar;
  fp.time_offset_ns = static_cast<std::int32_t>(
      std::min<std::uint32_t>(p.time_offset_ns, std::numeric_limits<std::int32_t>::max()));
  fp.covariance.setZero();
  return fp;
}

struct FusionStats {
  // From the radar's static/dynamic split.
  std::uint16_t radar_targets = 0;
  std::uint16_t static_count = 0;
  std::uint16_t dynamic_count = 0;
  std::uint16_t clutter_count = 0;
  std::uint16_t gated_out = 0;
  bool ego_valid = false;  // false: no split this scan, every decision held (see InputSelector)
  // Degeneracy: considered / matched radar points, ratio, decisions, per sector.
  DegeneracyResult degeneracy;
  // What the selector did with the LiDAR scan.
  std::uint32_t lidar_points_in = 0;           // points in the scan
  std::uint32_t lidar_over_capacity = 0;       // past max_lidar_points, ignored
  std::uint32_t lidar_non_finite = 0;          // not in the grid: they match nothing
  std::uint32_t lidar_dropped_in_sectors = 0;  // dropped because their sector was degraded
  std::uint32_t points_removed = 0;            // dynamic removal
  std::uint32_t removal_candidates = 0;        // LiDAR points within R_thres of a moving target
  std::uint32_t radar_points_added = 0;
  std::uint32_t singular_dynamic_targets = 0;  // skipped: covariance not positive definite
  // Moving radar targets of this scan's cycle and the earlier ones, and those of them used for
  // removal (all, or the ones confirmed across cycles).
  std::uint32_t dynamic_targets_pooled = 0;
  std::uint32_t dynamic_targets_used = 0;
  std::uint32_t earlier_cycles_used = 0;
  std::uint32_t earlier_cycles_ignored = 0;  // past kMaxEarlierCycles
};

class FusionInput {
 public:
  // point_capacity: LiDAR points plus radar points; removed_capacity: removed-index list.
  FusionInput(std::size_t point_capacity, std::size_t removed_capacity);
  FusionInput(const FusionInput&) = delete;
  FusionInput& operator=(const FusionInput&) = delete;
  FusionInput(FusionInput&&) = delete;
  FusionInput& operator=(FusionInput&&) = delete;

  // Forgets points, removed indices and statistics; capacity is kept.
  void clear() noexcept;

  // Appends a point; false (and nothing stored) when full.
  bool push(const FusionPoint& p) noexcept {
    if (size_ == capacity_) return false;
    points_[size_++] = p;
    return true;
  }
  // The removed-index buffer to write into and the count then used.
  std::span<std::uint32_t> removed_storage() noexcept {
    return {removed_.get(), removed_capacity_};
  }
  void set_removed_count(std::size_t n) noexcept {
    removed_size_ = n < removed_capacity_ ? n : removed_capacity_;
  }

  std::span<const FusionPoint> points() const noexcept { return {points_.get(), size_}; }
  // Indices into the LiDAR scan's points() of the points removed as dynamic.
  std::span<const std::uint32_t> removed() const noexcept {
    return {removed_.get(), removed_size_};
  }
  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return capacity_; }

  TimeNs start_ns = 0;         // the LiDAR scan's start
  TimeNs end_ns = 0;           // its end: the reference time of the radar points' positions
  TimeNs radar_time_ns = 0;    // the radar cycle used
  std::uint64_t sequence = 0;  // the LiDAR scan's sequence number
  FusionMode mode = FusionMode::kLidar;
  // The radar's own velocity in the radar frame and its covariance, as estimated this cycle.
  EgoVelocity ego{};
  FusionStats stats;

 private:
  std::unique_ptr<FusionPoint[]> points_;
  std::unique_ptr<std::uint32_t[]> removed_;
  std::size_t capacity_ = 0;
  std::size_t removed_capacity_ = 0;
  std::size_t size_ = 0;
  std::size_t removed_size_ = 0;
};

}  // namespace lrodom::core
