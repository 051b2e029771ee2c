#pragma once
// Ground truth in the TUM RGB-D trajectory format: one line per pose,
// "t x y z qx qy qz qw", t in seconds with 9 decimals (exact from the nanoseconds).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <ostream>

#include "core/common/time.hpp"

namespace lrodom::sim {

// Appends one line to out; call once per pose to stream a file of any length.
void write_tum(std::ostream& out, core::TimeNs t, const Eigen::Vector3d& position,
               const Eigen::Quaterniond& orientation);

}  // namespace lrodom::sim
