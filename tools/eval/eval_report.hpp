#pragma once
// EvalFigures as text for people, or as one JSON object for scripts (undefined figures, NaN, are
// null there, "n/a" in the text).
//
// JSON keys: alignment ("none", "se3", "sim3"), scale, truth_poses, estimate_poses,
// matched_poses, unmatched_poses, max_dt_s, interpolate, distance_m; APE: ape_rmse, ape_mean,
// ape_median, ape_max (metres), ape_rotation_rmse_deg; RPE over 1 frame: rpe_pairs_1frame,
// rpe_rmse_1frame (metres), rpe_rotation_rmse_deg_1frame; RPE over segments: segment_m,
// rpe_pairs_10m, rpe_rmse_10m, rpe_rotation_rmse_deg_10m, drift_percent. The "10m" keys keep
// their names whatever the segment length, so scripts need not build them; segment_m says it.

#include <ostream>

#include "tools/eval/evaluate.hpp"

namespace lrodom::eval {

void print_text(std::ostream& out, const EvalFigures& f);
void print_json(std::ostream& out, const EvalFigures& f);

}  // namespace lrodom::eval
