#pragma once
// The "degraded" label of one LiDAR scan (issue 4): a scan is degraded when more than 30 % of
// the rays that would hit a surface (static or moving, within range, smoke ignored) were lost to
// smoke or returned early from it. Rays that would see nothing are left out of both counts, so a
// scan half of sky does not look half as degraded; smoke returns on such rays are still counted
// as corrupted points by the LiDAR model's own statistics, not here.

#include <cstdint>

#include "tools/sim/scene/smoke_field.hpp"

namespace lrodom::sim {

struct ScanSmokeCounts {
  // In whole percent, so that the boundary case compares exactly (integers, no rounding).
  static constexpr std::uint32_t kDegradedPercent = 30;

  std::uint32_t surface_rays = 0;   // rays that would hit a surface without smoke
  std::uint32_t lost = 0;           // of those, lost to smoke
  std::uint32_t early_returns = 0;  // of those, returned early from smoke

  void count(bool hits_surface, SmokeFate fate) noexcept {
    if (!hits_surface) return;
    ++surface_rays;
    if (fate == SmokeFate::kLost) ++lost;
    if (fate == SmokeFate::kEarlyReturn) ++early_returns;
  }

  // The fraction of surface rays that smoke absorbed or corrupted (0 with no surface rays).
  double affected_fraction() const noexcept {
    if (surface_rays == 0) return 0.0;
    return static_cast<double>(lost + early_returns) / static_cast<double>(surface_rays);
  }

  // Strictly more than the threshold, so exactly 30 % is not degraded.
  bool degraded(std::uint32_t threshold_percent = kDegradedPercent) const noexcept {
    const std::uint64_t affected = std::uint64_t{lost} + early_returns;
    return 100 * affected > std::uint64_t{threshold_percent} * surface_rays;
  }
};

}  // namespace lrodom::sim
