#pragma once
// Alignment of an estimated trajectory onto its ground truth.
//
// An odometry's world frame is wherever it started, so before comparing, the estimate is moved
// by the transform that maps its positions onto the matched ground-truth positions best in the
// least-squares sense, in closed form (Umeyama 1991: SVD of the cross-covariance, with the sign
// fix that keeps a reflection out): SE(3), a rotation and a translation; or Sim(3), with a scale
// too, for an estimate whose scale is not to be graded. Positions alone determine the transform;
// orientations just go along.
// On collinear positions (a straight drive) the rotation about the line is undetermined: the
// aligned positions are still optimal, but the orientation errors then mean nothing. Position
// and yaw (kPositionYaw) is the alignment for an odometry whose world frame is levelled by
// gravity, as lrodom's is: a rotation about z only, which a straight drive still determines.

#include <cstddef>

#include "tools/eval/trajectory.hpp"

namespace lrodom::eval {

enum class AlignmentMode { kNone, kSe3, kSim3, kPositionYaw };

inline constexpr std::size_t kMinPosesToAlign = 3;

// p -> scale * rotation * p + translation; orientations are rotated by `rotation`.
struct Similarity {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  double scale = 1.0;
};

// The transform T minimising sum_k |truth_k - T(estimate_k)|^2 over positions paired by index;
// the identity for kNone. Throws std::invalid_argument when the sizes differ, when aligning
// fewer than kMinPosesToAlign poses, or for Sim(3) when the estimate's positions all coincide.
Similarity align(const Trajectory& estimate, const Trajectory& truth, AlignmentMode mode);

Trajectory transformed(const Trajectory& trajectory, const Similarity& transform);

}  // namespace lrodom::eval
