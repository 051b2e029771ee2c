// Association by time on hand-made clocks: which offsets match with the default 0.01 s, which
// ground-truth pose is nearest, and interpolation on a line driven at constant velocity.

#include <gtest/gtest.h>

#include <cmath>

#include "test/tools/eval/trajectory_builders.hpp"
#include "tools/eval/association.hpp"

namespace lrodom::eval {
namespace {

using test::kMs;
using test::kStartNs;

Trajectory shifted(Trajectory t, std::int64_t dt_ns) {
  for (StampedPose& p : t) p.time_ns += dt_ns;
  return t;
}

TEST(Association, FiveMillisecondsOffMatchesTwentyDoNot) {
  // Ground truth at 10 Hz, so an estimate 20 ms late is 80 ms from the next pose too.
  const Trajectory truth = test::straight_line(20, 1.0, 100 * kMs);
  const AssociationOptions defaults;

  const Association near = associate(truth, shifted(truth, 5 * kMs), defaults);
  EXPECT_EQ(near.estimate.size(), 20u);
  EXPECT_EQ(near.unmatched_estimates, 0u);
  for (std::size_t k = 0; k < near.truth.size(); ++k) {
    EXPECT_EQ(near.truth[k].time_ns, truth[k].time_ns);  // nearest keeps the truth's own time
    EXPECT_EQ(near.estimate[k].time_ns, truth[k].time_ns + 5 * kMs);
  }

  const Association far = associate(truth, shifted(truth, -20 * kMs), defaults);
  EXPECT_TRUE(far.estimate.empty());
  EXPECT_EQ(far.unmatched_estimates, 20u);

  AssociationOptions wider;
  wider.max_dt_ns = 25 * kMs;
  EXPECT_EQ(associate(truth, shifted(truth, -20 * kMs), wider).estimate.size(), 20u);
}

TEST(Association, TakesTheNearerOfTheTwoNeighbours) {
  const Trajectory truth = test::straight_line(2, 1.0, 100 * kMs);
  AssociationOptions options;
  options.max_dt_ns = 50 * kMs;
  Trajectory estimate(3);
  estimate[0].time_ns = kStartNs + 40 * kMs;
  estimate[1].time_ns = kStartNs + 50 * kMs;  // a tie: the earlier one
  estimate[2].time_ns = kStartNs + 60 * kMs;
  const Association a = associate(truth, estimate, options);
  ASSERT_EQ(a.truth.size(), 3u);
  EXPECT_EQ(a.truth[0].time_ns, kStartNs);
  EXPECT_EQ(a.truth[1].time_ns, kStartNs);
  EXPECT_EQ(a.truth[2].time_ns, kStartNs + 100 * kMs);
}

TEST(Association, InterpolationIsExactOnAConstantVelocityLine) {
  // 2 m/s along x while turning at 0.5 rad/s; truth at 10 Hz, estimates 37 ms after each pose.
  Trajectory truth = test::straight_line(10, 0.2, 100 * kMs);
  for (std::size_t k = 0; k < truth.size(); ++k) {
    truth[k].orientation =
        Eigen::AngleAxisd(0.05 * static_cast<double>(k), Eigen::Vector3d::UnitZ());
  }
  const Trajectory estimate = shifted(truth, 37 * kMs);
  AssociationOptions options;
  options.interpolate = true;
  const Association a = associate(truth, estimate, options);
  // The last estimate is past the last truth pose by more than 0.01 s.
  ASSERT_EQ(a.truth.size(), 9u);
  EXPECT_EQ(a.unmatched_estimates, 1u);
  for (std::size_t k = 0; k < a.truth.size(); ++k) {
    const double seconds = 0.1 * static_cast<double>(k) + 0.037;
    EXPECT_EQ(a.truth[k].time_ns, estimate[k].time_ns);
    EXPECT_NEAR(a.truth[k].position.x(), 2.0 * seconds, 1e-12);
    EXPECT_EQ(a.truth[k].position.y(), 0.0);
    const Eigen::AngleAxisd turn(a.truth[k].orientation);
    EXPECT_NEAR(turn.angle(), 0.5 * seconds, 1e-12);
    EXPECT_NEAR(turn.axis().z(), 1.0, 1e-12);
  }
}

TEST(Association, InterpolationTakesATruthPoseAtTheSameTimeAsItIs) {
  const Trajectory truth = test::straight_line(3, 1.0, 100 * kMs);
  AssociationOptions options;
  options.interpolate = true;
  const Association a = associate(truth, truth, options);
  ASSERT_EQ(a.truth.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(a.truth[k].position, truth[k].position);
}

TEST(Association, InterpolationDoesNotBridgeAGapOverOneSecond) {
  Trajectory truth = test::straight_line(2, 10.0, 2'000 * kMs);
  AssociationOptions options;
  options.interpolate = true;
  Trajectory estimate(2);
  estimate[0].time_ns = kStartNs + 1'000 * kMs;  // mid-gap: 1 s from either side
  estimate[1].time_ns = kStartNs + 2'005 * kMs;  // past the end: the nearest, 5 ms away
  const Association a = associate(truth, estimate, options);
  ASSERT_EQ(a.truth.size(), 1u);
  EXPECT_EQ(a.unmatched_estimates, 1u);
  EXPECT_EQ(a.truth[0].time_ns, truth[1].time_ns);

  options.max_interpolation_gap_ns = 2'000 * kMs;
  const Association bridged = associate(truth, estimate, options);
  ASSERT_EQ(bridged.truth.size(), 2u);
  EXPECT_NEAR(bridged.truth[0].position.x(), 5.0, 1e-12);
}

}  // namespace
}  // namespace lrodom::eval
