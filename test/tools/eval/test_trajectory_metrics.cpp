// APE, RPE and drift on hand-built poses whose errors are known without the code under test.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test/tools/eval/trajectory_builders.hpp"
#include "tools/eval/trajectory_metrics.hpp"

namespace lrodom::eval {
namespace {

using test::kMs;

// Each pose is the previous one moved by `step` in its own frame, then turned by `turn`.
Trajectory composed(std::size_t poses, const Eigen::Vector3d& step,
                    const Eigen::Quaterniond& turn) {
  Trajectory t(poses);
  for (std::size_t k = 1; k < poses; ++k) {
    t[k].time_ns = t[k - 1].time_ns + 100 * kMs;
    t[k].position = t[k - 1].position + t[k - 1].orientation * step;
    t[k].orientation = t[k - 1].orientation * turn;
  }
  return t;
}

TEST(TrajectoryMetrics, DistanceTravelledAddsTheSteps) {
  Trajectory t(3);
  t[1].position = {3, 4, 0};
  t[2].position = {3, 4, 12};
  EXPECT_EQ(distance_travelled(t), (std::vector<double>{0.0, 5.0, 17.0}));
}

TEST(TrajectoryMetrics, PairsByFrames) {
  EXPECT_EQ(pairs_by_frames(4, 1), (PosePairs{{0, 1}, {1, 2}, {2, 3}}));
  EXPECT_EQ(pairs_by_frames(4, 2), (PosePairs{{0, 2}, {1, 3}}));
  EXPECT_TRUE(pairs_by_frames(3, 5).empty());
}

TEST(TrajectoryMetrics, PairsByDistanceEndAtTheFirstPoseASegmentAway) {
  // From 0 m: 10 m is reached at pose 3; from 4 m: 15; from 9 m: 21; from 10 m: 21; from 15 m
  // the trajectory ends first.
  EXPECT_EQ(pairs_by_distance({0, 4, 9, 10, 15, 21}, 10.0),
            (PosePairs{{0, 3}, {1, 4}, {2, 5}, {3, 5}}));
}

TEST(TrajectoryMetrics, AbsoluteErrors) {
  Trajectory truth(1);
  Trajectory estimate(1);
  estimate[0].position = {0, 3, 4};
  estimate[0].orientation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
  const PoseErrors e = absolute_errors(truth, estimate);
  EXPECT_DOUBLE_EQ(e.translation_m.at(0), 5.0);
  EXPECT_NEAR(e.rotation_deg.at(0), 90.0, 1e-12);
}

TEST(TrajectoryMetrics, RelativeErrorOfOneFrame) {
  // The truth steps 1 m straight ahead; the estimate 1.1 m and turns 1 degree a step, so every
  // relative pose is off by 0.1 m and 1 degree, wherever the estimate has wandered to.
  const Trajectory truth = composed(6, {1, 0, 0}, Eigen::Quaterniond::Identity());
  const Trajectory estimate = composed(
      6, {1.1, 0, 0},
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 180, Eigen::Vector3d::UnitZ())));
  const RelativeErrors e = relative_errors(truth, estimate, pairs_by_frames(6, 1));
  ASSERT_EQ(e.translation_m.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(e.translation_m[k], 0.1, 1e-12);
    EXPECT_NEAR(e.rotation_deg[k], 1.0, 1e-12);
    EXPECT_NEAR(e.truth_distance_m[k], 1.0, 1e-12);
  }
}

TEST(TrajectoryMetrics, ScaleErrorOnAStraightLineIsTheDrift) {
  // 50 m in 1 m steps, the estimate 2 % long: every 10 m segment is 0.2 m off.
  const Trajectory truth = test::straight_line(51, 1.0, 100 * kMs);
  const Trajectory estimate = test::straight_line(51, 1.02, 100 * kMs);
  const RelativeErrors segments =
      relative_errors(truth, estimate, pairs_by_distance(distance_travelled(truth), 10.0));
  ASSERT_EQ(segments.translation_m.size(), 41u);
  for (const double e : segments.translation_m) EXPECT_NEAR(e, 0.2, 1e-12);
  EXPECT_NEAR(drift_percent(segments), 2.0, 1e-10);
}

TEST(TrajectoryMetrics, DriftOfNoSegmentsIsUndefined) {
  EXPECT_TRUE(std::isnan(drift_percent(RelativeErrors{})));
}

}  // namespace
}  // namespace lrodom::eval
