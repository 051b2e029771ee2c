#pragma once
// What the degeneracy detector decided for one scan: overall and per radar sector.

#include <array>
#include <cstdint>

#include "core/fusion/radar_sectors.hpp"

namespace lrodom::core {

struct SectorMatch {
  std::uint16_t considered = 0;  // static radar points in this sector inside the LiDAR coverage
  std::uint16_t matched = 0;     // of those, matched by the rule in use
  float ratio = 0.0f;            // matched / considered; 0 when none considered
  bool degraded = false;         // the decision in force (kept from before when !decided)
  bool decided = false;          // enough points this scan to decide (min_sector_points)
};

struct DegeneracyResult {
  std::uint16_t static_points = 0;  // static radar points given to the detector
  std::uint16_t considered = 0;     // of those, inside the LiDAR coverage
  std::uint16_t matched = 0;
  // Line-of-sight rule: in the coverage, but every cell around the point looked past it, so it
  // was not considered (parallax at an edge; no evidence either way).
  std::uint16_t looked_past = 0;
  float ratio = 0.0f;        // matched / considered; 0 when none considered
  bool lidar_usable = true;  // the decision in force (kept from before when !decided)
  bool decided = false;      // considered >= min_static_points this scan
  bool switched = false;     // lidar_usable changed at this scan
  std::uint8_t sector_count = 0;
  std::array<SectorMatch, kMaxRadarSectors> sectors{};

  bool any_sector_degraded() const noexcept {
    for (std::uint8_t s = 0; s < sector_count; ++s) {
      if (sectors[s].degraded) return true;
    }
    return false;
  }
};

}  // namespace lrodom::core
