// The whole evaluation on cases with hand-computed figures: a rigid or similarity motion of the
// truth, constant and alternating offsets, a scale error on a straight line, time offsets.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "test/tools/eval/trajectory_builders.hpp"
#include "tools/eval/evaluate.hpp"

namespace lrodom::eval {
namespace {

using test::kMs;

EvalOptions with_alignment(AlignmentMode mode) {
  EvalOptions options;
  options.alignment = mode;
  return options;
}

void expect_all_errors_below(const EvalFigures& f, double bound) {
  EXPECT_LT(f.ape_translation_m.max, bound);
  EXPECT_LT(f.ape_rotation_deg.max, bound);
  EXPECT_LT(f.rpe_1frame_translation_m.max, bound);
  EXPECT_LT(f.rpe_1frame_rotation_deg.max, bound);
  EXPECT_LT(f.rpe_segment_translation_m.max, bound);
  EXPECT_LT(f.rpe_segment_rotation_deg.max, bound);
  EXPECT_LT(f.drift_percent, bound);
}

TEST(Evaluate, ATrajectoryAgainstItselfIsZeroEverywhere) {
  const Trajectory truth = test::curve();
  for (const AlignmentMode mode :
       {AlignmentMode::kNone, AlignmentMode::kSe3, AlignmentMode::kSim3}) {
    const EvalFigures f = evaluate(truth, truth, with_alignment(mode));
    EXPECT_EQ(f.truth_poses, 200u);
    EXPECT_EQ(f.estimate_poses, 200u);
    EXPECT_EQ(f.matched_poses, 200u);
    EXPECT_EQ(f.unmatched_poses, 0u);
    EXPECT_NEAR(f.alignment.scale, 1.0, 1e-12);
    EXPECT_GT(f.rpe_segment_translation_m.count, 100u);
    expect_all_errors_below(f, 1e-9);
  }
}

TEST(Evaluate, Se3AlignmentRemovesARigidMotion) {
  const Trajectory truth = test::curve();
  const Eigen::Quaterniond rotation(
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  const Trajectory estimate = test::moved(truth, rotation, {5.0, -3.0, 2.0});
  const EvalFigures f = evaluate(truth, estimate, with_alignment(AlignmentMode::kSe3));
  expect_all_errors_below(f, 1e-9);
  // Without alignment the same estimate is metres off, but its relative poses are still exact.
  const EvalFigures raw = evaluate(truth, estimate, with_alignment(AlignmentMode::kNone));
  EXPECT_GT(raw.ape_translation_m.rmse, 1.0);
  EXPECT_LT(raw.rpe_1frame_translation_m.max, 1e-9);
}

TEST(Evaluate, Sim3AlignmentRecoversAScale) {
  const Trajectory truth = test::curve();
  const Eigen::Quaterniond rotation(Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitZ()));
  // The estimate is the truth shrunk to 40 %: aligning it back takes a scale of 2.5.
  const Trajectory estimate = test::moved(truth, rotation, {1.0, 2.0, 3.0}, 0.4);
  const EvalFigures f = evaluate(truth, estimate, with_alignment(AlignmentMode::kSim3));
  EXPECT_NEAR(f.alignment.scale, 2.5, 1e-12);
  expect_all_errors_below(f, 1e-9);
  EXPECT_GT(evaluate(truth, estimate, with_alignment(AlignmentMode::kSe3)).ape_translation_m.rmse,
            1.0);
}

TEST(Evaluate, AConstantOffsetIsTheApeWithoutAlignmentAndGoneWithIt) {
  const Trajectory truth = test::curve();
  const Trajectory estimate =
      test::moved(truth, Eigen::Quaterniond::Identity(), {0.1, 0.2, 0.2});  // 0.3 m long
  const EvalFigures raw = evaluate(truth, estimate, with_alignment(AlignmentMode::kNone));
  EXPECT_NEAR(raw.ape_translation_m.rmse, 0.3, 1e-12);
  EXPECT_NEAR(raw.ape_translation_m.mean, 0.3, 1e-12);
  EXPECT_NEAR(raw.ape_translation_m.median, 0.3, 1e-12);
  EXPECT_NEAR(raw.ape_translation_m.max, 0.3, 1e-12);
  EXPECT_LT(raw.ape_rotation_deg.max, 1e-9);
  EXPECT_LT(raw.rpe_segment_translation_m.max, 1e-9);
  EXPECT_LT(raw.drift_percent, 1e-9);
  expect_all_errors_below(evaluate(truth, estimate, with_alignment(AlignmentMode::kSe3)), 1e-9);
}

TEST(Evaluate, AlternatingOffsetsAcrossALineLeaveTheirSizeAfterAlignment) {
  // Offsets of 5 cm to the left and right, in the pattern + - - +: they average to nothing and
  // are uncorrelated with the position along the line, so no rotation or translation reduces
  // them, and every pose keeps its 5 cm.
  const Trajectory truth = test::straight_line(40, 1.0, 100 * kMs);
  Trajectory estimate = truth;
  for (std::size_t k = 0; k < estimate.size(); ++k) {
    estimate[k].position.y() = (k % 4 == 0 || k % 4 == 3) ? 0.05 : -0.05;
  }
  const EvalFigures f = evaluate(truth, estimate, with_alignment(AlignmentMode::kSe3));
  EXPECT_NEAR(f.ape_translation_m.rmse, 0.05, 1e-9);
  EXPECT_NEAR(f.ape_translation_m.mean, 0.05, 1e-9);
  EXPECT_NEAR(f.ape_translation_m.median, 0.05, 1e-9);
  EXPECT_NEAR(f.ape_translation_m.max, 0.05, 1e-9);
}

TEST(Evaluate, AScaleErrorOnAStraightLineDrifts) {
  // 50 m at 1 m per pose; the estimate runs 2 % long. Every 10 m segment (41 of them) is 0.2 m
  // off and every step 0.02 m, whether aligned rigidly or not; Sim(3) takes the scale out.
  const Trajectory truth = test::straight_line(51, 1.0, 100 * kMs);
  const Trajectory estimate = test::straight_line(51, 1.02, 100 * kMs);
  for (const AlignmentMode mode : {AlignmentMode::kNone, AlignmentMode::kSe3}) {
    const EvalFigures f = evaluate(truth, estimate, with_alignment(mode));
    EXPECT_NEAR(f.distance_m, 50.0, 1e-12);
    EXPECT_EQ(f.rpe_segment_translation_m.count, 41u);
    EXPECT_NEAR(f.rpe_segment_translation_m.rmse, 0.2, 1e-9);
    EXPECT_EQ(f.rpe_1frame_translation_m.count, 50u);
    EXPECT_NEAR(f.rpe_1frame_translation_m.rmse, 0.02, 1e-9);
    EXPECT_NEAR(f.drift_percent, 2.0, 1e-8);
  }
  EvalOptions twenty = with_alignment(AlignmentMode::kNone);
  twenty.segment_m = 20.0;
  const EvalFigures longer = evaluate(truth, estimate, twenty);
  EXPECT_EQ(longer.rpe_segment_translation_m.count, 31u);
  EXPECT_NEAR(longer.rpe_segment_translation_m.rmse, 0.4, 1e-9);
  EXPECT_NEAR(longer.drift_percent, 2.0, 1e-8);

  const EvalFigures sim3 = evaluate(truth, estimate, with_alignment(AlignmentMode::kSim3));
  EXPECT_NEAR(sim3.alignment.scale, 1.0 / 1.02, 1e-12);
  EXPECT_LT(sim3.drift_percent, 1e-9);
}

TEST(Evaluate, ARunShorterThanASegmentHasNoDrift) {
  const Trajectory truth = test::straight_line(5, 1.0, 100 * kMs);
  const EvalFigures f = evaluate(truth, truth, EvalOptions{});
  EXPECT_EQ(f.rpe_segment_translation_m.count, 0u);
  EXPECT_TRUE(std::isnan(f.rpe_segment_translation_m.rmse));
  EXPECT_TRUE(std::isnan(f.drift_percent));
}

TEST(Evaluate, InterpolatedTruthIsExactOnAConstantVelocityLine) {
  // 1 m/s, truth at 10 Hz; the estimate holds the true positions 37 ms after each truth pose.
  const Trajectory truth = test::straight_line(30, 0.1, 100 * kMs);
  Trajectory estimate = truth;
  for (StampedPose& p : estimate) {
    p.time_ns += 37 * kMs;
    p.position.x() += 0.037;
  }
  EvalOptions options = with_alignment(AlignmentMode::kNone);
  options.association.interpolate = true;
  const EvalFigures interpolated = evaluate(truth, estimate, options);
  EXPECT_EQ(interpolated.matched_poses, 29u);  // the last is past the truth's end
  EXPECT_EQ(interpolated.unmatched_poses, 1u);
  EXPECT_LT(interpolated.ape_translation_m.max, 1e-9);

  // The nearest truth pose is 37 ms earlier, 3.7 cm behind.
  options.association.interpolate = false;
  options.association.max_dt_ns = 40 * kMs;
  const EvalFigures nearest = evaluate(truth, estimate, options);
  EXPECT_EQ(nearest.matched_poses, 30u);
  EXPECT_NEAR(nearest.ape_translation_m.rmse, 0.037, 1e-9);
  EXPECT_NEAR(nearest.ape_translation_m.median, 0.037, 1e-9);
}

TEST(Evaluate, TooFewMatchesToAlignIsAClearError) {
  const Trajectory truth = test::curve();
  Trajectory estimate(truth.begin(), truth.begin() + 2);
  try {
    evaluate(truth, estimate, EvalOptions{});
    FAIL() << "aligned two poses";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("alignment needs at least 3 matched poses, but 2 of 2"),
              std::string::npos)
        << e.what();
  }
  for (StampedPose& p : estimate) p.time_ns += 20 * kMs;
  EXPECT_THROW(evaluate(truth, estimate, with_alignment(AlignmentMode::kNone)), std::runtime_error);
}

TEST(Evaluate, RefusesASegmentThatIsNotPositive) {
  EvalOptions options;
  options.segment_m = 0.0;
  EXPECT_THROW(evaluate(test::curve(), test::curve(), options), std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::eval
