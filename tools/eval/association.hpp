#pragma once
// Pairs each estimated pose with the ground truth at its time.
//
// Nearest (the default): the ground-truth pose nearest in time, if at most max_dt_ns away; on a
// tie the earlier one. Each estimate pose is matched on its own, so one ground-truth pose may
// serve two estimate poses.
// Interpolated: where two consecutive ground-truth poses bracket the estimate's time and lie at
// most max_interpolation_gap_ns apart, the ground truth at that very time: position linear in
// time, orientation by slerp. Elsewhere (before the first pose, after the last, across a wider
// gap) nearest as above, so the ends of a run are not lost to a few milliseconds.
// Estimate poses left without ground truth are counted, so a report can say how many.

#include <cstddef>
#include <cstdint>

#include "tools/eval/trajectory.hpp"

namespace lrodom::eval {

struct AssociationOptions {
  std::int64_t max_dt_ns = 10'000'000;  // 0.01 s
  bool interpolate = false;
  // 1 s: ground truth is written at 100 Hz or more; a wider hole is missing data, not a step.
  std::int64_t max_interpolation_gap_ns = 1'000'000'000;
};

struct Association {
  // truth[k] is the ground truth for estimate[k], in the estimate's time order. Interpolated
  // ground truth carries the estimate's time, nearest ground truth its own.
  Trajectory truth;
  Trajectory estimate;
  std::size_t unmatched_estimates = 0;
};

Association associate(const Trajectory& truth, const Trajectory& estimate,
                      const AssociationOptions& options);

}  // namespace lrodom::eval
