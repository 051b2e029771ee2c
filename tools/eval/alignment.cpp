#include "tools/eval/alignment.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lrodom::eval {

Similarity align(const Trajectory& estimate, const Trajectory& truth, AlignmentMode mode) {
  if (estimate.size() != truth.size()) {
    throw std::invalid_argument("alignment needs paired poses, got " +
                                std::to_string(estimate.size()) + " estimated and " +
                                std::to_string(truth.size()) + " true");
  }
  if (mode == AlignmentMode::kNone) return {};
  const std::size_t n = estimate.size();
  if (n < kMinPosesToAlign) {
    throw std::invalid_argument("alignment needs at least " + std::to_string(kMinPosesToAlign) +
                                " matched poses, got " + std::to_string(n));
  }
  Eigen::Vector3d mean_estimate = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_truth = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    mean_estimate += estimate[k].position;
    mean_truth += truth[k].position;
  }
  mean_estimate /= static_cast<double>(n);
  mean_truth /= static_cast<double>(n);

  if (mode == AlignmentMode::kPositionYaw) {
    // The yaw that minimises the squared distances of the centred positions' xy parts:
    // atan2 of the sums of their cross and dot products (z takes only the translation).
    double cross = 0.0, dot = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector3d e = estimate[k].position - mean_estimate;
      const Eigen::Vector3d t = truth[k].position - mean_truth;
      cross += e.x() * t.y() - e.y() * t.x();
      dot += e.x() * t.x() + e.y() * t.y();
    }
    Similarity transform;
    transform.rotation =
        Eigen::AngleAxisd(std::atan2(cross, dot), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    transform.translation = mean_truth - transform.rotation * mean_estimate;
    return transform;
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // truth against estimate
  double estimate_variance = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d e = estimate[k].position - mean_estimate;
    covariance += (truth[k].position - mean_truth) * e.transpose();
    estimate_variance += e.squaredNorm();
  }
  covariance /= static_cast<double>(n);
  estimate_variance /= static_cast<double>(n);

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  // U V^T may be a reflection; flipping the axis of the smallest singular value gives the best
  // proper rotation.
  Eigen::Vector3d sign = Eigen::Vector3d::Ones();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) sign.z() = -1.0;

  Similarity transform;
  transform.rotation = svd.matrixU() * sign.asDiagonal() * svd.matrixV().transpose();
  if (mode == AlignmentMode::kSim3) {
    if (!(estimate_variance > 0.0)) {
      throw std::invalid_argument(
          "Sim(3) alignment needs estimated positions that are not all one");
    }
    transform.scale = svd.singularValues().dot(sign) / estimate_variance;
  }
  transform.translation = mean_truth - transform.scale * transform.rotation * mean_estimate;
  return transform;
}

Trajectory transformed(const Trajectory& trajectory, const Similarity& transform) {
  const Eigen::Quaterniond rotation(transform.rotation);
  Trajectory result;
  result.reserve(trajectory.size());
  for (const StampedPose& pose : trajectory) {
    StampedPose moved;
    moved.time_ns = pose.time_ns;
    moved.position = transform.scale * transform.rotation * pose.position + transform.translation;
    moved.orientation = (rotation * pose.orientation).normalized();
    result.push_back(moved);
  }
  return result;
}

}  // namespace lrodom::eval
