#include "tools/eval/trajectory_metrics.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace lrodom::eval {
namespace {

double angle_deg(const Eigen::Quaterniond& q) {
  // atan2 keeps small angles accurate, where acos(w) loses half the digits.
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w())) * 180.0 / std::numbers::pi;
}

}  // namespace

std::vector<double> distance_travelled(const Trajectory& truth) {
  std::vector<double> distance(truth.size(), 0.0);
  for (std::size_t k = 1; k < truth.size(); ++k) {
    distance[k] = distance[k - 1] + (truth[k].position - truth[k - 1].position).norm();
  }
  return distance;
}

PosePairs pairs_by_frames(std::size_t poses, std::size_t delta) {
  PosePairs pairs;
  for (std::size_t i = 0; i + delta < poses; ++i) pairs.emplace_back(i, i + delta);
  return pairs;
}

PosePairs pairs_by_distance(const std::vector<double>& distance_travelled, double segment_m) {
  PosePairs pairs;
  const std::size_t n = distance_travelled.size();
  // The end of a segment never moves back as its start moves on, so one pass finds them all.
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (j <= i) j = i + 1;
    while (j < n && distance_travelled[j] - distance_travelled[i] < segment_m) ++j;
    if (j == n) break;
    pairs.emplace_back(i, j);
  }
  return pairs;
}

PoseErrors absolute_errors(const Trajectory& truth, const Trajectory& estimate) {
  PoseErrors errors;
  for (std::size_t k = 0; k < truth.size() && k < estimate.size(); ++k) {
    errors.translation_m.push_back((estimate[k].position - truth[k].position).norm());
    errors.rotation_deg.push_back(
        angle_deg(truth[k].orientation.conjugate() * estimate[k].orientation));
  }
  return errors;
}

RelativeErrors relative_errors(const Trajectory& truth, const Trajectory& estimate,
                               const PosePairs& pairs) {
  const std::vector<double> distance = distance_travelled(truth);
  RelativeErrors errors;
  for (const auto& [i, j] : pairs) {
    const Eigen::Quaterniond truth_from_i = truth[i].orientation.conjugate();
    const Eigen::Quaterniond estimate_from_i = estimate[i].orientation.conjugate();
    const Eigen::Vector3d truth_step = truth_from_i * (truth[j].position - truth[i].position);
    const Eigen::Vector3d estimate_step =
        estimate_from_i * (estimate[j].position - estimate[i].position);
    const Eigen::Quaterniond truth_turn = truth_from_i * truth[j].orientation;
    const Eigen::Quaterniond estimate_turn = estimate_from_i * estimate[j].orientation;
    // E's translation is truth_turn^-1 (estimate_step - truth_step): a rotation, so its length
    // is that of the difference.
    errors.translation_m.push_back((estimate_step - truth_step).norm());
    errors.rotation_deg.push_back(angle_deg(truth_turn.conjugate() * estimate_turn));
    errors.truth_distance_m.push_back(distance[j] - distance[i]);
  }
  return errors;
}

double drift_percent(const RelativeErrors& segments) {
  if (segments.translation_m.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (std::size_t k = 0; k < segments.translation_m.size(); ++k) {
    sum += segments.translation_m[k] / segments.truth_distance_m[k];
  }
  return 100.0 * sum / static_cast<double>(segments.translation_m.size());
}

}  // namespace lrodom::eval
