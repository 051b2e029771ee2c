#pragma once
// Trajectories whose geometry the tests know in closed form, and a rigid or similarity motion
// applied to them with Eigen alone (not with the code under test).

#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>

#include "tools/eval/trajectory.hpp"

namespace lrodom::eval::test {

// An epoch-sized start, where a time through a double would lose its nanoseconds.
inline constexpr std::int64_t kStartNs = 1'780'308'000'000'000'000;
inline constexpr std::int64_t kMs = 1'000'000;

// Along +x from the origin, `step_m` apart, facing +x, every `period_ns`.
inline Trajectory straight_line(std::size_t poses, double step_m, std::int64_t period_ns) {
  Trajectory t;
  for (std::size_t k = 0; k < poses; ++k) {
    StampedPose p;
    p.time_ns = kStartNs + static_cast<std::int64_t>(k) * period_ns;
    p.position = {static_cast<double>(k) * step_m, 0.0, 0.0};
    t.push_back(p);
  }
  return t;
}

// 200 poses at 10 Hz round most of a circle of radius 20 m, bobbing up and down, heading along
// the circle and pitching: not collinear and not planar, so an alignment is fully determined.
inline Trajectory curve() {
  Trajectory t;
  for (std::size_t k = 0; k < 200; ++k) {
    const double a = 0.025 * static_cast<double>(k);
    StampedPose p;
    p.time_ns = kStartNs + static_cast<std::int64_t>(k) * 100 * kMs;
    p.position = {20.0 * std::cos(a), 20.0 * std::sin(a), 0.5 * std::sin(3.0 * a)};
    p.orientation = Eigen::AngleAxisd(a + std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(0.1 * std::sin(a), Eigen::Vector3d::UnitY());
    t.push_back(p);
  }
  return t;
}

// p -> scale * rotation * p + translation; orientations rotated.
inline Trajectory moved(const Trajectory& trajectory, const Eigen::Quaterniond& rotation,
                        const Eigen::Vector3d& translation, double scale = 1.0) {
  Trajectory result = trajectory;
  for (StampedPose& p : result) {
    p.position = scale * (rotation * p.position) + translation;
    p.orientation = rotation * p.orientation;
  }
  return result;
}

}  // namespace lrodom::eval::test
