// Umeyama alignment against transforms the tests applied themselves.

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "test/tools/eval/trajectory_builders.hpp"
#include "tools/eval/alignment.hpp"

namespace lrodom::eval {
namespace {

const Eigen::Quaterniond kRotation(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
const Eigen::Vector3d kTranslation(1.0, -2.0, 0.5);

TEST(Alignment, Se3RecoversARigidTransform) {
  const Trajectory estimate = test::curve();
  const Trajectory truth = test::moved(estimate, kRotation, kTranslation);
  const Similarity s = align(estimate, truth, AlignmentMode::kSe3);
  EXPECT_TRUE(s.rotation.isApprox(kRotation.toRotationMatrix(), 1e-12));
  EXPECT_TRUE(s.translation.isApprox(kTranslation, 1e-12));
  EXPECT_EQ(s.scale, 1.0);
}

TEST(Alignment, PositionYawRecoversAYawAndTranslationEvenOnAStraightLine) {
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(-2.1, Eigen::Vector3d::UnitZ()));
  const Trajectory estimate = test::curve();
  const Similarity s =
      align(estimate, test::moved(estimate, yaw, kTranslation), AlignmentMode::kPositionYaw);
  EXPECT_TRUE(s.rotation.isApprox(yaw.toRotationMatrix(), 1e-12));
  EXPECT_TRUE(s.translation.isApprox(kTranslation, 1e-12));
  // A straight drive along x, turned by the yaw: SE(3) may roll about the line, posyaw cannot.
  Trajectory line;
  for (int k = 0; k < 20; ++k) {
    line.push_back(
        {k * 100'000'000LL, Eigen::Vector3d(0.5 * k, 0.0, 0.0), Eigen::Quaterniond::Identity()});
  }
  const Similarity straight =
      align(line, test::moved(line, yaw, kTranslation), AlignmentMode::kPositionYaw);
  EXPECT_TRUE(straight.rotation.isApprox(yaw.toRotationMatrix(), 1e-12));
  EXPECT_TRUE(straight.translation.isApprox(kTranslation, 1e-12));
}

TEST(Alignment, Sim3RecoversAScale) {
  const Trajectory estimate = test::curve();
  const Trajectory truth = test::moved(estimate, kRotation, kTranslation, 2.5);
  const Similarity s = align(estimate, truth, AlignmentMode::kSim3);
  EXPECT_NEAR(s.scale, 2.5, 1e-12);
  EXPECT_TRUE(s.rotation.isApprox(kRotation.toRotationMatrix(), 1e-12));
  EXPECT_TRUE(s.translation.isApprox(kTranslation, 1e-12));
}

TEST(Alignment, AMirroredPlaneIsMatchedByARotationNotAReflection) {
  // Points in the plane z = 0 mirrored in y: the reflection diag(1, -1, 1) and the half turn
  // about x, diag(1, -1, -1), both map them exactly; only the second is a rotation.
  Trajectory estimate(4);
  estimate[0].position = {0, 0, 0};
  estimate[1].position = {4, 1, 0};
  estimate[2].position = {1, 3, 0};
  estimate[3].position = {-2, 2, 0};
  Trajectory truth = estimate;
  for (StampedPose& p : truth) p.position.y() = -p.position.y();
  const Similarity s = align(estimate, truth, AlignmentMode::kSe3);
  EXPECT_TRUE(s.rotation.isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(), 1e-12))
      << s.rotation;
  EXPECT_NEAR(s.translation.norm(), 0.0, 1e-12);
}

TEST(Alignment, ARotationStaysProperWhenTheBestFitWouldMirror) {
  // Not planar: no rotation maps the mirror image; the best one still has determinant +1.
  const Trajectory estimate = test::curve();
  Trajectory truth = estimate;
  for (StampedPose& p : truth) p.position.z() = -p.position.z();
  const Similarity s = align(estimate, truth, AlignmentMode::kSim3);
  EXPECT_NEAR(s.rotation.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((s.rotation * s.rotation.transpose()).isIdentity(1e-12));
}

TEST(Alignment, NoneIsTheIdentity) {
  const Trajectory estimate = test::curve();
  const Similarity s =
      align(estimate, test::moved(estimate, kRotation, kTranslation), AlignmentMode::kNone);
  EXPECT_TRUE(s.rotation.isIdentity());
  EXPECT_TRUE(s.translation.isZero());
  EXPECT_EQ(s.scale, 1.0);
}

TEST(Alignment, RefusesTooFewOrUnpairedPoses) {
  const Trajectory two(2);
  EXPECT_THROW(align(two, two, AlignmentMode::kSe3), std::invalid_argument);
  EXPECT_NO_THROW(align(two, two, AlignmentMode::kNone));
  EXPECT_THROW(align(Trajectory(3), Trajectory(4), AlignmentMode::kSe3), std::invalid_argument);
  EXPECT_THROW(align(Trajectory(3), Trajectory(3), AlignmentMode::kSim3), std::invalid_argument);
}

TEST(Alignment, TransformedMovesPositionsAndTurnsOrientations) {
  Trajectory t(1);
  t[0].position = {1, 0, 0};
  Similarity s;
  s.rotation = Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  s.translation = {0, 0, 1};
  s.scale = 2.0;
  const Trajectory moved = transformed(t, s);
  EXPECT_TRUE(moved[0].position.isApprox(Eigen::Vector3d(0, 2, 1), 1e-15));
  EXPECT_TRUE(moved[0].orientation.isApprox(
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ())),
      1e-15));
}

}  // namespace
}  // namespace lrodom::eval
