#include "tools/eval/association.hpp"

#include <algorithm>
#include <iterator>
#include <optional>

namespace lrodom::eval {
namespace {

StampedPose interpolate(const StampedPose& before, const StampedPose& after, std::int64_t t) {
  // Both differences are exact integers; only their ratio is rounded.
  const double f =
      static_cast<double>(t - before.time_ns) / static_cast<double>(after.time_ns - before.time_ns);
  StampedPose pose;
  pose.time_ns = t;
  pose.position = before.position + f * (after.position - before.position);
  pose.orientation = before.orientation.slerp(f, after.orientation);
  return pose;
}

std::optional<StampedPose> truth_at(const Trajectory& truth, std::int64_t t,
                                    const AssociationOptions& options) {
  const auto after = std::lower_bound(
      truth.begin(), truth.end(), t,
      [](const StampedPose& pose, std::int64_t time) { return pose.time_ns < time; });
  const bool has_after = after != truth.end();
  const bool has_before = after != truth.begin();
  if (has_after && after->time_ns == t) return *after;
  if (options.interpolate && has_before && has_after &&
      after->time_ns - std::prev(after)->time_ns <= options.max_interpolation_gap_ns) {
    return interpolate(*std::prev(after), *after, t);
  }
  const StampedPose* nearest = nullptr;
  if (has_before) nearest = &*std::prev(after);
  if (has_after && (nearest == nullptr || after->time_ns - t < t - nearest->time_ns)) {
    nearest = &*after;
  }
  if (nearest == nullptr) return std::nullopt;
  const std::int64_t dt = nearest->time_ns > t ? nearest->time_ns - t : t - nearest->time_ns;
  if (dt > options.max_dt_ns) return std::nullopt;
  return *nearest;
}

}  // namespace

Association associate(const Trajectory& truth, const Trajectory& estimate,
                      const AssociationOptions& options) {
  Association association;
  for (const StampedPose& pose : estimate) {
    const std::optional<StampedPose> matched = truth_at(truth, pose.time_ns, options);
    if (!matched) {
      ++association.unmatched_estimates;
      continue;
    }
    association.truth.push_back(*matched);
    association.estimate.push_back(pose);
  }
  return association;
}

}  // namespace lrodom::eval
