#pragma once
// Moving radar targets confirmed across radar cycles, before they remove LiDAR points.
//
// Why: a target the radar splits as moving is not always a moving object. A multipath ghost or
// a clutter detection with a Doppler that fits no static world is an outlier of the ego-velocity
// fit too, and where it falls on a wall or a parked car it would remove their LiDAR points. A
// real object returns in the next cycles close to where it was; clutter does not, and ghosts
// wander with the geometry of the mirror. So, once the moving targets of several cycles are
// pooled, a target is kept only when a target of another cycle lies within the confirmation
// radius of it (in the LiDAR frame's xy plane, after each was carried to the scan's time).

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/fusion/dynamic_point_filter.hpp"

namespace lrodom::core {

struct CycleTarget {
  DynamicTarget target;
  std::uint32_t cycle = 0;  // any label that tells the cycles apart
};

// Reorders `pooled` (sorted by x) and writes the confirmed targets into `confirmed`, in that
// order; returns how many were written (at most confirmed.size(); the rest are dropped).
// O(n log n + pairs within the radius in x). radius_m <= 0 confirms nothing.
std::size_t confirm_across_cycles(std::span<CycleTarget> pooled, float radius_m,
                                  std::span<DynamicTarget> confirmed) noexcept;

}  // namespace lrodom::core
