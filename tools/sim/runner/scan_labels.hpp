#pragma once
// The per-scan labels of a run, labels/lidar_scans.csv, one line per revolution of the head:
//
//   scan, first_ns, last_ns, partial, rays, deleted_rays, returns, surface_rays, smoke_lost,
//   smoke_returns, affected_fraction, degraded, moving_hits, sector0 .. sector7,
//   radar_sector0 .. radar_sector7
//
// A scan runs from azimuth 0 to 360 deg of each laser's own firing azimuth (the drivers' default
// cut), first_ns and last_ns are its first and last firing on the true time base, partial marks
// the run's last scan and its first unless the run starts at azimuth 0: they do not cover a
// whole turn. rays counts the records fired,
// deleted_rays those in packets the deletion window left out of the capture, returns the
// records that carry a range (smoke returns included). surface_rays, smoke_lost, smoke_returns,
// affected_fraction and degraded follow ScanSmokeCounts (scan_smoke_counts.hpp): degraded when
// more than 30 % of the rays that would hit a surface were lost to smoke or returned from it.
// moving_hits counts the rays whose surface is a moving object. sector i is the affected
// fraction of the surface rays fired at sensor azimuth [45 i, 45 (i + 1)) deg (clockwise from
// the LiDAR's x axis, as the packets count azimuth), for smoke that blinds part of the view.
// radar_sector i is the same over the radar's field of view, as a per-sector selector splits it:
// the surface rays whose true surface point, seen from the radar, lies at radar azimuth
// [-h + 2 h i / 8, -h + 2 h (i + 1) / 8) for the half field of view h (radar azimuth counts
// counter-clockwise, so sector 0 is the rightmost); surface points outside it are in none.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <span>

#include "core/common/time.hpp"
#include "tools/sim/lidar/lidar_simulator.hpp"
#include "tools/sim/runner/text_output.hpp"
#include "tools/sim/scene/scan_smoke_counts.hpp"

namespace lrodom::sim {

class ScanLabeler {
 public:
  static constexpr std::size_t kSectors = 8;

  // Writes the header line. `radar_from_lidar` maps LiDAR-frame points into the radar frame;
  // `radar_half_fov_rad` is the radar's azimuth half field of view.
  ScanLabeler(TextOutput& out, const Eigen::Isometry3d& radar_from_lidar,
              double radar_half_fov_rad);

  // One packet's records, in firing order.
  void add_packet(const LidarSimulator& lidar, std::span<const RayTruth> truth, bool deleted);
  // Writes the last scan, marked partial.
  void finish();

  std::uint64_t scans() const noexcept { return scans_; }
  std::uint64_t degraded_scans() const noexcept { return degraded_; }

 private:
  struct Scan {
    core::TimeNs first_ns = 0;
    core::TimeNs last_ns = 0;
    std::uint32_t rays = 0;
    std::uint32_t deleted_rays = 0;
    std::uint32_t returns = 0;
    std::uint32_t moving_hits = 0;
    ScanSmokeCounts smoke;
    std::array<ScanSmokeCounts, kSectors> sectors{};
    std::array<ScanSmokeCounts, kSectors> radar_sectors{};
  };

  void write(bool partial);

  // A run starting within this of azimuth 0 covers its first turn whole.
  static constexpr double kWholeTurnStartDeg = 1e-6;

  TextOutput& out_;
  Eigen::Isometry3d radar_from_lidar_;
  double radar_half_fov_rad_;
  bool first_scan_partial_ = true;
  Scan scan_;
  double previous_azimuth_ = -1.0;
  std::uint64_t scans_ = 0;
  std::uint64_t degraded_ = 0;
};

}  // namespace lrodom::sim
