#pragma once
// The whole evaluation of an estimated trajectory against its ground truth, as lrodom-eval prints
// it and lrodom-bench can run in-process: associate by time (association.hpp), align
// (alignment.hpp), then the errors (trajectory_metrics.hpp) of the aligned estimate.

#include <cstddef>

#include "tools/eval/alignment.hpp"
#include "tools/eval/association.hpp"
#include "tools/eval/error_statistics.hpp"
#include "tools/eval/trajectory.hpp"

namespace lrodom::eval {

struct EvalOptions {
  AssociationOptions association;
  AlignmentMode alignment = AlignmentMode::kSe3;
  double segment_m = 10.0;  // RPE segments and drift; ground-truth distance travelled
};

struct EvalFigures {
  EvalOptions options;
  std::size_t truth_poses = 0;
  std::size_t estimate_poses = 0;
  std::size_t matched_poses = 0;
  std::size_t unmatched_poses = 0;  // estimate poses without ground truth
  Similarity alignment;             // applied to the estimate
  // The ground truth's path length through the matched poses: what the segments measure.
  double distance_m = 0.0;
  ErrorStatistics ape_translation_m;
  ErrorStatistics ape_rotation_deg;
  ErrorStatistics rpe_1frame_translation_m;  // consecutive matched poses
  ErrorStatistics rpe_1frame_rotation_deg;
  ErrorStatistics rpe_segment_translation_m;  // options.segment_m segments from every pose
  ErrorStatistics rpe_segment_rotation_deg;
  double drift_percent = ErrorStatistics::kUndefined;  // NaN without a whole segment
};

// Throws std::invalid_argument for a segment length that is not positive, and
// std::runtime_error when no estimate pose matched or too few to align.
EvalFigures evaluate(const Trajectory& truth, const Trajectory& estimate,
                     const EvalOptions& options);

}  // namespace lrodom::eval
