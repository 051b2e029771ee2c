#pragma once
// The ground truth of a run, sampled on the true time base from its start to its end inclusive:
//
//   groundtruth.tum     the body (IMU) pose in the world frame, "t x y z qx qy qz qw", at
//                       Scenario::groundtruth_rate_hz
//   labels/objects.csv  t_ns, object, kind, center_x, center_y, center_z, length, width, height,
//                       yaw_rad, vx, vy, vz, yaw_rate: each moving object's oriented box (yaw
//                       about world z from world x, counter-clockwise), the velocity of its centre
//                       and its yaw rate, at Scenario::object_label_rate_hz
//
// Objects move smoothly, so a box between two label lines is their interpolation to within
// speed^2 / (8 * radius * rate^2) or so: well under a centimetre at 100 Hz for a pedestrian.

#include <cstdint>
#include <string>

#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::sim {

struct TruthPassSummary {
  std::uint64_t poses = 0;
  std::uint64_t object_lines = 0;
};

// Throws std::runtime_error when a file cannot be written.
TruthPassSummary write_truth(const Scenario& scenario, const std::string& tum_path,
                             const std::string& labels_dir);

}  // namespace lrodom::sim
