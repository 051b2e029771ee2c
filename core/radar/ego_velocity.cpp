#include "core/radar/ego_velocity.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace lrodom::core {
namespace {

// The fewest targets that can say anything (3 unknowns) and the fewest that also estimate the
// noise (one degree of freedom left for sigma^2).
constexpr std::size_t kMinTargets = 3;
constexpr std::size_t kMinInliers = 4;

// |det| of a sample's three unit directions (the volume they span) below which the sample is
// skipped: the 3 x 3 solve would only amplify rounding. Far below any sample of a real field of
// view (e.g. 0.2 for directions 50 deg apart in azimuth and 15 deg in elevation).
constexpr double kMinSampleVolume = 1e-6;

std::size_t validated_iterations(const EgoVelocityConfig& config) {
  validate(config);
  return ransac_iterations(config.outlier_probability, config.success_probability);
}

}  // namespace

const char* to_string(EgoVelocityStatus status) noexcept {
  switch (status) {
    case EgoVelocityStatus::kValid:
      return "valid";
    case EgoVelocityStatus::kZeroVelocity:
      return "zero velocity";
    case EgoVelocityStatus::kTooFewTargets:
      return "too few targets";
    case EgoVelocityStatus::kIllConditioned:
      return "ill-conditioned";
    case EgoVelocityStatus::kUncertain:
      return "uncertain";
  }
  return "unknown";
}

EgoVelocityEstimator::EgoVelocityEstimator(const EgoVelocityConfig& config)
    : config_(config),
      iterations_(validated_iterations(config)),
      generator_(config.seed) {}

EgoVelocity EgoVelocityEstimator::estimate(const RadarScan& scan, RadarSplit& split,
                                           const VelocityPrior* prior) noexcept {
  split.clear();
  const std::size_t total = std::min<std::size_t>(scan.count, RadarScan::kCapacity);
  const std::size_t n = gate(scan);
  split.gated_out = static_cast<std::uint16_t>(total - n);

  EgoVelocity result;
  if (n < kMinTargets) return result;

  // Standing still: most Doppler speeds near zero. Tested before RANSAC because at rest every
  // hypothesis near zero fits and the fit's noise estimate means little.
  for (std::size_t k = 0; k < n; ++k) scratch_[k] = std::abs(doppler_[k]);
  const std::size_t percentile = 3 * n / 4;
  std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(percentile),
                   scratch_.begin() + static_cast<std::ptrdiff_t>(n));
  if (scratch_[percentile] < config_.zero_velocity_threshold_mps) {
    result = zero_velocity(n);
    label(scan, n, split);
    return result;
  }
  if (n < kMinInliers) return result;

  std::size_t best_count = 0;
  Eigen::Vector3d best_velocity = Eigen::Vector3d::Zero();
  // The best hypothesis inside the prior's gate, the prior itself to begin with.
  std::size_t prior_best_count = 0;
  Eigen::Vector3d prior_best_velocity = Eigen::Vector3d::Zero();
  Eigen::LDLT<Eigen::Matrix3d> prior_gate;
  if (prior != nullptr) {
    const double floor = config_.inlier_threshold_mps * config_.inlier_threshold_mps;
    prior_gate.compute(prior->covariance + floor * Eigen::Matrix3d::Identity());
    if (prior_gate.info() != Eigen::Success || !prior->velocity.allFinite()) prior = nullptr;
  }
  const auto inside_prior = [&](const Eigen::Vector3d& v) {
    const Eigen::Vector3d d = v - prior->velocity;
    return d.dot(prior_gate.solve(d)) < config_.prior_gate_sq;
  };
  if (prior != nullptr) {
    prior_best_velocity = prior->velocity;
    prior_best_count = count_inliers(prior->velocity, n);
  }
  bool usable_sample = false;
  for (std::size_t iteration = 0; iteration < iterations_; ++iteration) {
    std::size_t picked[3];
    sample(n, picked);
    Eigen::Matrix3d a;
    Eigen::Vector3d b;
    for (int row = 0; row < 3; ++row) {
      a.row(row) = direction_[picked[row]].transpose();
      b[row] = -doppler_[picked[row]];
    }
    const double det = a.determinant();
    if (!(std::abs(det) >= kMinSampleVolume)) continue;
    usable_sample = true;
    const Eigen::Vector3d v = a.inverse() * b;
    const std::size_t count = count_inliers(v, n);
    if (prior != nullptr && count > prior_best_count && inside_prior(v)) {
      prior_best_count = count;
      prior_best_velocity = v;
    }
    if (count > best_count) {
      best_count = count;
      best_velocity = v;
      if (count == n) break;  // nothing can beat all of them
    }
  }
  const bool from_prior = prior != nullptr && prior_best_count >= config_.min_prior_inliers &&
                          !inside_prior(best_velocity);
  if (from_prior) {
    usable_sample = true;
    best_velocity = prior_best_velocity;
  }
  if (!usable_sample) {
    result.status = EgoVelocityStatus::kIllConditioned;
    return result;
  }
  const std::size_t inliers = mark_inliers(best_velocity, n);
  if (inliers < kMinInliers) {
    result.inliers = static_cast<std::uint16_t>(inliers);
    return result;
  }
  result = fit_inliers(n);
  result.from_prior = from_prior;
  if (result.valid()) label(scan, n, split);
  return result;
}

std::size_t EgoVelocityEstimator::gate(const RadarScan& scan) noexcept {
  const RadarTargetGate& g = config_.gate;
  const std::size_t total = std::min<std::size_t>(scan.count, RadarScan::kCapacity);
  std::size_t n = 0;
  for (std::size_t i = 0; i < total; ++i) {
    const RadarPoint& p = scan.points[i];
    // Written so that a NaN fails every comparison and so the gate.
    const bool in_gate = p.range_m >= g.min_range_m && p.range_m <= g.max_range_m &&
                         std::abs(p.azimuth_rad) <= g.max_abs_azimuth_rad &&
                         std::abs(p.elevation_rad) <= g.max_abs_elevation_rad &&
                         p.snr_db >= g.min_snr_db && std::isfinite(p.radial_speed_mps);
    if (!in_gate) continue;
    const Eigen::Vector3d position(p.x, p.y, p.z);
    const double norm = position.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) continue;
    direction_[n] = position / norm;
    doppler_[n] = p.radial_speed_mps;
    scan_index_[n] = static_cast<std::uint16_t>(i);
    ++n;
  }
  return n;
}

EgoVelocity EgoVelocityEstimator::zero_velocity(std::size_t n) noexcept {
  EgoVelocity result;
  result.status = EgoVelocityStatus::kZeroVelocity;
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    inlier_[k] = std::abs(doppler_[k]) < config_.zero_velocity_threshold_mps;
    count += inlier_[k] ? 1 : 0;
  }
  result.inliers = static_cast<std::uint16_t>(count);
  const double sigma = 0.5 * config_.zero_velocity_threshold_mps;
  result.covariance = Eigen::Matrix3d::Identity() * (sigma * sigma);
  return result;
}

void EgoVelocityEstimator::sample(std::size_t n, std::size_t out[3]) noexcept {
  // Partial Fisher-Yates without a shuffled array: draw from n, n - 1 and n - 2 values and step
  // over those already taken. The modulo's bias is below n / 2^64: negligible for n <= 256.
  const std::size_t first = static_cast<std::size_t>(generator_() % n);
  std::size_t second = static_cast<std::size_t>(generator_() % (n - 1));
  if (second >= first) ++second;
  std::size_t third = static_cast<std::size_t>(generator_() % (n - 2));
  const std::size_t low = std::min(first, second);
  const std::size_t high = std::max(first, second);
  if (third >= low) ++third;
  if (third >= high) ++third;
  out[0] = first;
  out[1] = second;
  out[2] = third;
}

std::size_t EgoVelocityEstimator::count_inliers(const Eigen::Vector3d& v,
                                                std::size_t n) const noexcept {
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    count += std::abs(direction_[k].dot(v) + doppler_[k]) < config_.inlier_threshold_mps ? 1 : 0;
  }
  return count;
}

std::size_t EgoVelocityEstimator::mark_inliers(const Eigen::Vector3d& v, std::size_t n) noexcept {
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    inlier_[k] = std::abs(direction_[k].dot(v) + doppler_[k]) < config_.inlier_threshold_mps;
    count += inlier_[k] ? 1 : 0;
  }
  return count;
}

EgoVelocity EgoVelocityEstimator::fit_inliers(std::size_t n) const noexcept {
  EgoVelocity result;
  // Normal equations over the inliers: rows u_k of H, y_k = -v_d,k. Accumulated in 3 x 3 form,
  // so the fit needs no storage that grows with the target count.
  Eigen::Matrix3d hth = Eigen::Matrix3d::Zero();
  Eigen::Vector3d hty = Eigen::Vector3d::Zero();
  std::size_t m = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!inlier_[k]) continue;
    hth.noalias() += direction_[k] * direction_[k].transpose();
    hty -= direction_[k] * doppler_[k];
    ++m;
  }
  result.inliers = static_cast<std::uint16_t>(m);

  // One eigendecomposition gives both the condition number and the inverse.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(hth);
  const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
  if (eigen.info() != Eigen::Success || !(lambda[0] > 0.0) ||
      lambda[2] > config_.max_condition_number * lambda[0]) {
    result.status = EgoVelocityStatus::kIllConditioned;
    return result;
  }
  const Eigen::Matrix3d& vectors = eigen.eigenvectors();
  const Eigen::Matrix3d hth_inverse =
      vectors * lambda.cwiseInverse().asDiagonal() * vectors.transpose();
  const Eigen::Vector3d v = hth_inverse * hty;

  double residual_squares = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!inlier_[k]) continue;
    const double e = direction_[k].dot(v) + doppler_[k];
    residual_squares += e * e;
  }
  const double sigma_squared = residual_squares / static_cast<double>(m - 3);
  result.velocity = v;
  result.covariance = sigma_squared * hth_inverse;
  const bool too_uncertain =
      (result.covariance.diagonal().array().sqrt() > config_.max_sigma_mps.array()).any();
  result.status = too_uncertain ? EgoVelocityStatus::kUncertain : EgoVelocityStatus::kValid;
  return result;
}

void EgoVelocityEstimator::label(const RadarScan& scan, std::size_t n,
                                 RadarSplit& split) const noexcept {
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint16_t index = scan_index_[k];
    if (inlier_[k]) {
      split.static_targets[split.static_count++] = index;
    } else if (scan.points[index].snr_db >= config_.min_dynamic_snr_db) {
      split.dynamic_targets[split.dynamic_count++] = index;
    } else {
      ++split.clutter_count;
    }
  }
}

}  // namespace lrodom::core
