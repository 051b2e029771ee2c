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
//
// Beyond the paper, a line-of-sight match rule (MatchRule::kLineOfSight). The paper's rule asks
// whether any LiDAR point lies within d_th1 of a radar point. Under partial smoke that is almost
// always so: a fifth of the rays still reaching a wall leave a LiDAR point within 1 m of nearly
// every radar point on it, and returns from the smoke itself a few metres out land near radar
// points on the ground or on nearby objects; on the simulator's smoke the paper's rule flagged
// 9 % of the degraded scans. The line-of-sight rule instead asks what the LiDAR saw along the
// radar point's direction, seen from the LiDAR: in a range image of the scan (RangeImage), the
// cells of the rings within a few degrees of the point's elevation and the columns within a few
// degrees of its azimuth either see the point's surface (a range within d_th1 of the point's),
// are blocked (a nearer return: smoke, or an occluder), look beyond (a farther return) or are
// empty (the ray was lost). The point matches when at least one cell sees it and the cells that
// see it are at least line_of_sight_min_share of those that see, are blocked or are empty: the
// share of rays that got through, which smoke lowers whether it absorbs rays or returns them.
// Beyond cells are left out because the radar sits low on the bumper, 2 m ahead of and more
// than 1 m below the LiDAR: near the edge of an object the LiDAR may look past the surface the
// radar saw, which says nothing about smoke. A point whose cells all look beyond is not
// considered (counted in looked_past); neither is one with no ring within the window.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <numbers>
#include <span>

#include "core/common/enum_name.hpp"
#include "core/fusion/degeneracy_result.hpp"
#include "core/fusion/point_grid.hpp"
#include "core/fusion/range_image.hpp"

namespace lrodom::core {

// The part of space the LiDAR can see, in the LiDAR frame. Defaults: VLP-16.
struct LidarCoverage {
  double min_elevation_rad = -15.0 * std::numbers::pi / 180.0;  // the lowest beam
  double max_elevation_rad = 15.0 * std::numbers::pi / 180.0;   // the highest beam
  // 1 deg inside both: a point at the edge is a coin toss.
  double margin_rad = 1.0 * std::numbers::pi / 180.0;
  double min_range_m = 0.5;
  double max_range_m = 100.0;
};

// kNearest: the paper's rule, a LiDAR point within d_th1 of the radar point (3-D). kLineOfSight:
// the share of the LiDAR's rays along the radar point's direction that reach its surface
// (within d_th1 in range); see the top of this file.
enum class MatchRule : std::uint8_t { kNearest, kLineOfSight };
inline constexpr std::array<EnumName<MatchRule>, 2> kMatchRuleNames{{
    {"nearest", MatchRule::kNearest},
    {"line_of_sight", MatchRule::kLineOfSight},
}};

// How the scan's decision is made. kPooledRatio: the paper, matched / considered over the whole
// scan above usable_ratio. kEverySector: the LiDAR is unusable when every sector decided this scan
// (at least min_decided_sectors of them) is degraded, i.e. it is blind in every direction the
// radar can check. Why: a plume ahead covers the radar's whole field of view (100 deg) long
// before it covers 30 % of the LiDAR's 360 deg, so a pooled ratio reads an approach towards smoke
// as a blinded LiDAR; on the simulator's smoke that was 60 % of the pooled rule's false alarms.
enum class ScanDecision : std::uint8_t { kPooledRatio, kEverySector };
inline constexpr std::array<EnumName<ScanDecision>, 2> kScanDecisionNames{{
    {"pooled_ratio", ScanDecision::kPooledRatio},
    {"every_sector", ScanDecision::kEverySector},
}};

// Defaults chosen on the simulator (lrodom-bench selector, seed 1, scan mode, commit 7dfbd27's
// radar model). On `smoke`, degeneracy recall / precision per scan:
//   paper (kNearest, kPooledRatio, no hysteresis)               0.094 / 0.486
//   kLineOfSight, kPooledRatio, no hysteresis, min_share 0.5    0.896 / 0.573
//   kLineOfSight, kEverySector, hysteresis 3, min_share 0.5     0.896 / 0.961
//   kLineOfSight, kEverySector, hysteresis 5, min_share 0.7     0.964 / 0.964  (the defaults)
//   kNearest, kEverySector, hysteresis 3                        0.000 / -
// No false alarm on `carpark` (no smoke) with the defaults. Where the radar cannot look the
// defaults cannot either: on `smoke-partial` the labels call a scan degraded when more than 30 %
// of all 360 deg of rays are lost, which a plume on the right does while the radar's left
// sectors stay clear, so kEverySector keeps the LiDAR there (recall 0.012, and 82 scans called
// blind that the 360 deg label does not); that scenario is for the sector mode. In sector mode
// a sector's decision rests on about 10 points, and a clear sector matches about 88 % at
// min_share 0.7, so at usable_ratio 0.7 a sector flickers to degraded: sector recall / precision
// on `smoke` 0.769 / 0.231 and on `smoke-partial` 0.931 / 0.108. sector_usable_ratio sets the
// sectors' own threshold: 0.5: 0.737 / 0.414 and 0.895 / 0.198; 0.4: 0.713 / 0.554 and
// 0.891 / 0.263; 0.3 (the default): 0.699 / 0.613 and 0.880 / 0.293; 0.2: 0.689 / 0.615 and
// 0.876 / 0.297. The labels count the LiDAR's rays per sector, while a radar point behind a
// thinner part of the plume already loses its line of sight, hence the low precision on
// `smoke-partial`; the paper's rule gave 0.358 / 0.479 on `smoke`.
struct DegeneracyConfig {
  ScanDecision scan_decision = ScanDecision::kEverySector;
  std::uint8_t min_decided_sectors = 3;  // kEverySector: fewer decided keeps the previous decision
  MatchRule match_rule = MatchRule::kLineOfSight;
  float match_distance_m = 1.0f;  // d_th1: matched when the nearest LiDAR point is closer
  float usable_ratio = 0.7f;      // r_thres: usable when matched / considered is above it
  // A sector's own decision in force (SectorMatch::degraded, what the sector mode acts on):
  // usable when its ratio is above this. Lower than usable_ratio because a sector decides on
  // about 10 points, and a clear sector's share flickers below 0.7 (see below);
  // kEverySector's scan decision still counts sectors at usable_ratio.
  float sector_usable_ratio = 0.3f;
  std::uint16_t min_static_points = 10;  // fewer considered: keep the previous decision
  // Per sector. Smaller than the scan's minimum: 128 targets, about 70 % static, over 8 sectors
  // leave about 10 per sector, and fewer once the coverage gate has taken the near ground.
  std::uint16_t min_sector_points = 5;
  // Consecutive scans that must disagree with the decision in force before it switches; 0 or 1
  // switch at once (off, the paper's behaviour). Scans without enough points neither count
  // nor reset the streak. 5 (0.5 s at 10 Hz): a single scan's verdict rests on some 10 points per
  // sector and flickers; and leaving a plume, the smoke behind the vehicle (out of the radar's
  // view) still blinds the LiDAR for about a second after the radar's view has cleared. The
  // price is 5 scans of lag each way. Switching to blind at once and back only after 5 clear
  // scans was measured too: recall 0.964 but precision 0.685 on `smoke` (the radar sees a plume
  // ahead before it covers 30 % of the LiDAR's 360 deg), and false alarms on `carpark`.
  std::uint16_t hysteresis_scans = 5;
  LidarCoverage coverage;

  // kLineOfSight only. The window: rings within +-1.5 deg of the point's elevation are one or two
  // VLP-16 rings (2 deg apart), and the radar's elevation error (sigma 1 deg) rarely leaves both;
  // +-1 deg of azimuth is a few radar azimuth sigmas (0.5 deg) and 5 columns of 0.5 deg.
  float line_of_sight_ring_window_deg = 1.5f;
  float line_of_sight_azimuth_window_deg = 1.0f;
  // Matched: sees / (sees + blocked + empty) >= this. With the defaults above, on `smoke`:
  // 0.3 gives 0.802 / 0.969, 0.5 0.896 / 0.961 (hysteresis 3), 0.7 0.964 / 0.964 (hysteresis 5).
  // In clear air about 9 % of radar points within 30 m still fail at 0.5 (near-ground points,
  // where a ring's range changes metres per degree); in dense smoke about a fifth of the rays
  // get through, far below either share.
  float line_of_sight_min_share = 0.7f;
  RangeImageConfig range_image;  // rings' elevations and the azimuth bin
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

  // Matches the targets by the nearest rule against a grid built with GridPlane::kXyz over the
  // LiDAR scan and updates the decisions. The result stays valid until the next call.
  const DegeneracyResult& update(std::span<const StaticTarget> targets,
                                 const PointGrid& lidar_grid) noexcept;

  // The same by the line-of-sight rule, against a range image of the scan. Each overload applies
  // its own rule whatever config().match_rule says; the caller picks by it.
  const DegeneracyResult& update(std::span<const StaticTarget> targets,
                                 const RangeImage& lidar_image) noexcept;

  // Keeps every decision as it is (no usable radar split this scan) and reports that.
  const DegeneracyResult& hold() noexcept;

  // Back to the start-up state: LiDAR usable, no sector degraded.
  void reset() noexcept;

  const DegeneracyResult& result() const noexcept { return result_; }
  const DegeneracyConfig& config() const noexcept { return config_; }

 private:
  // Applies one scan's raw verdict to a decision with the hysteresis streak.
  bool apply(bool current, bool raw, std::uint16_t& streak) const noexcept;
  // Counts one considered target, then (decide) turns the counts into decisions.
  void tally(const StaticTarget& t, bool matched) noexcept;
  const DegeneracyResult& decide() noexcept;

  DegeneracyConfig config_;
  double min_elevation_ = 0.0;
  double max_elevation_ = 0.0;
  float ring_window_rad_ = 0.0f;
  float azimuth_window_rad_ = 0.0f;
  DegeneracyResult result_;
  std::uint16_t scan_streak_ = 0;
  std::array<std::uint16_t, kMaxRadarSectors> sector_streak_{};
};

}  // namespace lrodom::core
