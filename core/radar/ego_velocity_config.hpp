#pragma once
// Parameters of the radar ego-velocity estimator, with the defaults of the reference estimator
// (Doer and Trommer's reve) unless a comment says otherwise.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <numbers>

namespace lrodom::core {

// Which targets take part at all. Applied to the sensor's polar fields (range_m, azimuth_rad,
// elevation_rad, snr_db): these are what the sensor measured, and the limits are stated in them.
// Bounds are inclusive; a target with a non-finite field fails.
struct RadarTargetGate {
  double min_range_m = 0.25;
  double max_range_m = 100.0;
  double max_abs_azimuth_rad = 60.0 * std::numbers::pi / 180.0;
  double max_abs_elevation_rad = 60.0 * std::numbers::pi / 180.0;
  // reve's 5 dB: just under the 6 dB at which the simulator's radar (and a typical sensor's CFAR)
  // reports a target at all, so the gate drops only what the sensor itself calls marginal.
  double min_snr_db = 5.0;
};

struct EgoVelocityConfig {
  RadarTargetGate gate;
  // A target is consistent with a velocity v when |u . v + v_d| is below this (m/s).
  double inlier_threshold_mps = 0.15;
  // RANSAC iterations = log(1 - success) / log(1 - (1 - outlier)^3), truncated (as reve does):
  // 37 for these defaults.
  double outlier_probability = 0.4;
  double success_probability = 0.9999;
  // If the 75th percentile of |v_d| is below this, the radar stands still (m/s).
  double zero_velocity_threshold_mps = 0.05;
  // Largest allowed eigenvalue ratio of H^T H over the inliers' directions.
  double max_condition_number = 1000.0;
  // Largest allowed standard deviation of each velocity component (m/s), radar x, y, z.
  Eigen::Vector3d max_sigma_mps{0.2, 0.15, 0.2};
  // Outliers of the velocity fit at or above this SNR are moving objects; weaker ones are counted
  // as clutter (multipath, sidelobes, noise peaks, which sit near the detection threshold). Moving
  // targets feed the removal of LiDAR points, where a false one costs real points, so the bar is
  // 5 dB above the gate's. Not in reve, which keeps no dynamic set.
  double min_dynamic_snr_db = 10.0;
  // With a prior (the odometry's predicted radar velocity): when RANSAC's winner lies outside
  // the prior's chi-square gate (prior covariance plus inlier_threshold_mps^2), the best
  // hypothesis inside it wins instead, the prior itself among them, if it has at least
  // min_prior_inliers inliers. A large moving object that fills the target list (an oncoming
  // truck in a tunnel: 115 of 124 targets) then no longer passes for the static world. Not in
  // reve, which has no prior.
  double prior_gate_sq = 11.34;  // chi-square, 3 degrees of freedom, 0.99
  std::size_t min_prior_inliers = 6;
  // Seed of the RANSAC generator: the same seed and input sequence give the same output.
  std::uint64_t seed = 1;
};

// More RANSAC iterations than this are refused: the estimator runs within the core thread's
// fixed budget (each iteration costs one pass over up to 256 targets).
inline constexpr std::size_t kMaxRansacIterations = 1000;

// RANSAC iterations for a 3-point sample: log(1 - success) / log(1 - (1 - outlier)^3),
// truncated, at least 1. Expects outlier in [0, 1) and success in (0, 1).
std::size_t ransac_iterations(double outlier_probability, double success_probability) noexcept;

// Throws std::invalid_argument naming the first bad field, its value and what is allowed.
void validate(const EgoVelocityConfig& config);

}  // namespace lrodom::core
