#pragma once
// Errors of an (aligned) estimate against its ground truth, pose k of one against pose k of the
// other, as paired by association.hpp.
//
// APE, the absolute pose error at pose k: the distance between the positions, in metres, and the
// angle of R_truth^-1 R_estimate, in degrees.
//
// RPE, the relative pose error of a pair i < j: each trajectory's motion from i to j,
// D = T_i^-1 T_j, compared as E = D_truth^-1 D_estimate; the error is |translation(E)| in metres
// and angle(E) in degrees. It does not depend on the estimate's world frame, so SE(3) alignment
// leaves it unchanged; Sim(3) alignment scales it.
// The pairs: (k, k + delta) over every k (consecutive poses for delta 1); or segments: for every
// pose i, the first j whose ground-truth distance travelled from i reaches the segment length.
//
// Drift, after KITTI's translational error for one segment length: the mean over the segments
// of |translation(E)| / the segment's ground-truth distance travelled, in percent. KITTI divides
// by the nominal length; the distance actually travelled exceeds it by up to one pose's step,
// and dividing by it keeps a low pose rate from biasing the drift low.

#include <cstddef>
#include <utility>
#include <vector>

#include "tools/eval/trajectory.hpp"

namespace lrodom::eval {

struct PoseErrors {
  std::vector<double> translation_m;
  std::vector<double> rotation_deg;
};

struct RelativeErrors : PoseErrors {
  std::vector<double> truth_distance_m;  // travelled from i to j, per pair
};

using PosePairs = std::vector<std::pair<std::size_t, std::size_t>>;

// The ground-truth path length up to each pose: element k is the sum of the steps up to k.
std::vector<double> distance_travelled(const Trajectory& truth);

PosePairs pairs_by_frames(std::size_t poses, std::size_t delta);
PosePairs pairs_by_distance(const std::vector<double>& distance_travelled, double segment_m);

PoseErrors absolute_errors(const Trajectory& truth, const Trajectory& estimate);
RelativeErrors relative_errors(const Trajectory& truth, const Trajectory& estimate,
                               const PosePairs& pairs);

// NaN when there are no segments.
double drift_percent(const RelativeErrors& segments);

}  // namespace lrodom::eval
