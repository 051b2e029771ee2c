#include "tools/eval/evaluate.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/eval/trajectory_metrics.hpp"

namespace lrodom::eval {
namespace {

void check_enough_matches(const EvalFigures& f) {
  const bool aligning = f.options.alignment != AlignmentMode::kNone;
  const std::size_t needed = aligning ? kMinPosesToAlign : 1;
  if (f.matched_poses >= needed) return;
  char how[96];
  std::snprintf(how, sizeof how, "%swithin %.3f s",
                f.options.association.interpolate ? "by interpolation or " : "",
                static_cast<double>(f.options.association.max_dt_ns) * 1e-9);
  const std::string matched = std::to_string(f.matched_poses) + " of " +
                              std::to_string(f.estimate_poses) +
                              " estimate poses matched the ground truth (" +
                              std::to_string(f.truth_poses) + " poses) " + how;
  throw std::runtime_error(aligning ? "alignment needs at least " + std::to_string(needed) +
                                          " matched poses, but " + matched
                                    : matched);
}

}  // namespace

EvalFigures evaluate(const Trajectory& truth, const Trajectory& estimate,
                     const EvalOptions& options) {
  if (!(options.segment_m > 0.0) || !std::isfinite(options.segment_m)) {
    throw std::invalid_argument("the segment length must be a positive number of metres");
  }
  EvalFigures f;
  f.options = options;
  f.truth_poses = truth.size();
  f.estimate_poses = estimate.size();
  const Association matched = associate(truth, estimate, options.association);
  f.matched_poses = matched.estimate.size();
  f.unmatched_poses = matched.unmatched_estimates;
  check_enough_matches(f);

  f.alignment = align(matched.estimate, matched.truth, options.alignment);
  const Trajectory aligned = transformed(matched.estimate, f.alignment);
  const std::vector<double> distance = distance_travelled(matched.truth);
  f.distance_m = distance.back();

  const PoseErrors ape = absolute_errors(matched.truth, aligned);
  f.ape_translation_m = error_statistics(ape.translation_m);
  f.ape_rotation_deg = error_statistics(ape.rotation_deg);

  const RelativeErrors frames =
      relative_errors(matched.truth, aligned, pairs_by_frames(f.matched_poses, 1));
  f.rpe_1frame_translation_m = error_statistics(frames.translation_m);
  f.rpe_1frame_rotation_deg = error_statistics(frames.rotation_deg);

  const RelativeErrors segments =
      relative_errors(matched.truth, aligned, pairs_by_distance(distance, options.segment_m));
  f.rpe_segment_translation_m = error_statistics(segments.translation_m);
  f.rpe_segment_rotation_deg = error_statistics(segments.rotation_deg);
  f.drift_percent = drift_percent(segments);
  return f;
}

}  // namespace lrodom::eval
