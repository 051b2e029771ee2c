#pragma once
// The vehicle's true motion: a Path driven along a SpeedProfile.
//
// The body x axis is the path tangent (heading and pitch follow the path and its slope) and the
// body y axis stays horizontal (no roll), so the frame is defined by the path alone, also while
// standing still. A vehicle path never runs vertical, where that frame would be undefined.
// Everything below is evaluated analytically from the one C2 curve, so velocity, acceleration
// and angular rate are the exact derivatives of the pose: integrating them gives the pose back.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/common/time.hpp"
#include "tools/sim/motion/path.hpp"
#include "tools/sim/motion/speed_profile.hpp"

namespace lrodom::sim {

using core::TimeNs;

struct TrajectoryConfig {
  std::vector<Eigen::Vector3d> waypoints;  // world frame (z up); z may follow the ground
  SpeedProfileConfig speed;
  TimeNs start_ns = 0;  // when the start standstill begins
};

struct BodyState {
  TimeNs time_ns = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body to world
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               // world
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();           // world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // body
};

class Trajectory {
 public:
  // Throws std::invalid_argument on bad waypoints or speeds (see Path and SpeedProfile).
  explicit Trajectory(const TrajectoryConfig& config);

  // Before start_ns() and after end_ns() the vehicle stands at the first or last pose.
  BodyState state(TimeNs t) const noexcept;

  TimeNs start_ns() const noexcept { return start_ns_; }
  TimeNs end_ns() const noexcept { return end_ns_; }
  double length_m() const noexcept { return path_.length(); }

 private:
  Path path_;
  SpeedProfile profile_;
  TimeNs start_ns_;
  TimeNs end_ns_;
};

}  // namespace lrodom::sim
