#pragma once
// A trajectory: poses of one body in one world frame, in strictly increasing time.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace lrodom::eval {

struct StampedPose {
  std::int64_t time_ns = 0;  // lrodom's time base: nanoseconds
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // unit, body to world
};

using Trajectory = std::vector<StampedPose>;

}  // namespace lrodom::eval
