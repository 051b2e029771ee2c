#pragma once
// LiDAR degeneracy detection (the paper's Algorithm 1, lines on d_th1 / r_thres): static radar
// points, already moved into the LiDAR frame at the LiDAR scan's reference time, are matched
// against the scan; when too few find a LiDAR point nearby, the LiDAR is taken to be blinded.
//
// Beyond the paper, a coverage gate: a radar point the LiDAR cannot geometrically see does not
// count as unmatched. The radar sits low on the front bumper, so its returns from the near
// ground and the lower parts of nearby objects lie below the LiDAR's lowest beam; counting them
// would read a clear LiDAR as degraded. Only radar points whose elevation seen from the LiDAR
// origin is inside the LiDAR's vertical field of view shrunk by a margin, and whose range is
// inside the LiDAR's range, are considered.
//
// Beyond the paper, sectors: the same test per azimuth sector of the radar's field of view, so
// a smoke plume that covers part of the view degrades only the sectors it covers.

#include <Eigen/Core>
#include <cstdint>
#include <span>

#include "core/fusion/degeneracy_result.hpp"
#include "core/fusion/point_grid.hpp"

namespace lrodom::core {

// The part of space the LiDAR can see, in the LiDAR frame. Defaults: VLP-16.
struct LidarCoverage {
  double min_elevation_rad = -0.261799;  // -15 deg, the lowest beam
  double max_elevation_rad = 0.261799;   // +15 deg, the highest beam
  double margin_rad = 0.0174533;         // 1 deg inside both: a point at the edge is a coin toss
  double min_range_m = 0.5;
  double max_range_m = 100.0;
};

struct DegeneracyConfig {
  float match_distance_m = 1.0f;         // d_th1: matched when the nearest LiDAR point is closer
  float usable_ratio = 0.7f;             // r_thres: usable when matched / considered is above it
  std::uint16_t min_static_points = 10;  // fewer considered: keep the previous decision
  // Per sector. Smaller than the scan's minimum: 128 targets, about 70 % static, over 8 sectors
  // leave about 10 per sector, and fewer once the coverage gate has taken the near ground.
  std::uint16_t min_sector_points = 5;
  // Consecutive scans that must disagree with the decision in force before it switches; 0 or 1
  // switch at once (off, the paper's behaviour). Scans without enough points neither count
  // nor reset the streak.
  std::uint16_t hysteresis_scans = 0;
  LidarCoverage coverage;
};

// One static radar point as the detector sees it.
struct StaticTarget {
  Eigen::Vector3f lidar_position;  // LiDAR frame, at the LiDAR scan's reference time
  std::int32_t sector = -1;        // radar sector (RadarSectors::sector_of), -1 outside the FOV
};

class DegeneracyDetector {
 public:
  DegeneracyDetector(const DegeneracyConfig& config, std::size_t sector_count) noexcept;

  // Whether the LiDAR can see a point at p (LiDAR frame).
  bool in_coverage(const Eigen::Vector3f& p) const noexcept;

  // Matches the targets against a grid built with GridPlane::kXyz over the LiDAR scan and
  // updates the decisions. The result stays valid until the next call.
  const DegeneracyResult& update(std::span<const StaticTarget> targets,
                                 const PointGrid& lidar_grid) noexcept;

  // Keeps every decision as it is (no usable radar split this scan) and reports that.
  const DegeneracyResult& hold() noexcept;

  // Back to the start-up state: LiDAR usable, no sector degraded.
  void reset() noexcept;

  const DegeneracyResult& result() const noexcept { return result_; }
  const DegeneracyConfig& config() const noexcept { return config_; }

 private:
  // Applies one scan's raw verdict to a decision with the hysteresis streak.
  bool apply(bool current, bool raw, std::uint16_t& streak) const noexcept;

  DegeneracyConfig config_;
  double min_elevation_ = 0.0;
  double max_elevation_ = 0.0;
  DegeneracyResult result_;
  std::uint16_t scan_streak_ = 0;
  std::array<std::uint16_t, kMaxRadarSectors> sector_streak_{};
};

}  // namespace lrodom::core
