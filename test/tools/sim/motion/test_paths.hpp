#pragma once
// Trajectories the motion tests share, with their parameters spelled out so the tests can
// hand-compute what the IMU must see.

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "tools/sim/motion/trajectory.hpp"

namespace lrodom::sim::test {

// Straight from the origin along +x, rising by `slope` (dz/dx).
inline TrajectoryConfig straight(double slope, double speed) {
  TrajectoryConfig c;
  for (double x : {0.0, 10.0, 25.0, 50.0}) c.waypoints.emplace_back(x, 0.0, slope * x);
  c.speed = {speed, 2.0, 1.0, 1.0, {}};
  return c;
}

// 1.5 left turns on a circle of the given radius, from the origin heading +x, centre (0, r).
inline TrajectoryConfig circle(double radius, double speed) {
  TrajectoryConfig c;
  for (int k = 0; k <= 108; ++k) {
    const double theta = k * 5.0 * std::numbers::pi / 180.0;
    c.waypoints.emplace_back(radius * std::sin(theta), radius * (1.0 - std::cos(theta)), 0.0);
  }
  c.speed = {speed, 3.0, 0.0, 0.0, {}};
  return c;
}

// About 60 s of winding, climbing and descending path with standstill at both ends.
inline TrajectoryConfig winding() {
  TrajectoryConfig c;
  c.waypoints = {{0, 0, 0},     {10, 0, 0},    {20, 5, 0.5}, {30, 5, 1.0},
                 {40, -5, 0.8}, {50, -5, 0.3}, {60, 5, 0.0}, {70, 10, 0.0}};
  c.speed = {1.5, 3.0, 2.0, 2.0, {}};
  c.start_ns = 1'000'000'000'000;  // a non-zero epoch, as in a real run
  return c;
}

}  // namespace lrodom::sim::test
