#pragma once
// Configuration of the input selector, with documented defaults (the paper's thresholds).

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/common/enum_name.hpp"
#include "core/fusion/degeneracy_detector.hpp"
#include "core/fusion/dynamic_point_filter.hpp"
#include "core/fusion/radar_sectors.hpp"
#include "core/radar/radar_noise_model.hpp"

namespace lrodom::core {

// kScan: one decision for the whole scan (the paper). kSector: per radar sector, the degraded
// sectors' LiDAR points replaced by their radar static points (beyond the paper). Both make the
// same scan decision (smoke, seed 1: recall / precision 0.964 / 0.964). Measured per radar
// sector in sector mode: `smoke` 0.699 / 0.613, `smoke-partial` 0.880 / 0.293, and `carpark`
// (no smoke) 486 of 2621 scans made hybrid. The scan mode is the default: the sector mode drops
// more clear sectors than smoky ones.
enum class SelectorMode : std::uint8_t { kScan, kSector };

// Names in lrodomd.yaml (`odometry.selector.mode`) and on the bench's command line.
inline constexpr std::array<EnumName<SelectorMode>, 2> kSelectorModeNames{{
    {"scan", SelectorMode::kScan},
    {"sector", SelectorMode::kSector},
}};

struct SelectorConfig {
  SelectorMode mode = SelectorMode::kScan;
  // false: the LiDAR is never used, every scan gives the radar's static points (kRadar); the
  // odometry's radar-only method.
  bool use_lidar = true;
  // d_th1, r_thres, minimum counts, hysteresis, coverage gate; the match rule (line of sight by
  // default, the paper's nearest neighbour selectable) and how the scan is decided.
  DegeneracyConfig degeneracy;
  DynamicFilterConfig dynamic;  // R_thres, d_th2^2, the object-extent prior (0.3 m by default)
  SectorLayout sectors;         // 8 sectors over +-50 deg
  RadarNoiseModel noise;        // radar point covariance
  std::size_t max_lidar_points = 60000;  // a VLP-16 turn at 5 Hz is about 58,000 points
  std::size_t grid_buckets = std::size_t{1} << 16;
  // Cell size of the scan's grid; 0 means "the larger query radius" (d_th1 for matching,
  // R_thres for removal), the smallest size for which a query visits at most 3 cells per axis.
  float grid_cell_m = 0.0f;
};

}  // namespace lrodom::core
