#pragma once
// The radar's own velocity from one scan's Doppler speeds, and the split of its targets into
// static, moving and clutter: 3-point RANSAC, then least squares over the inliers.
//
// A static target seen in unit direction u (radar frame) with radial speed v_d satisfies
// u . v_r = -v_d, v_r the radar's velocity (v_d < 0 when the target approaches). Moving targets
// and clutter break that equation and come out as RANSAC outliers.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>

#include "core/common/radar_scan.hpp"
#include "core/radar/ego_velocity_config.hpp"

namespace lrodom::core {

enum class EgoVelocityStatus : std::uint8_t {
  kValid,           // RANSAC-LSQ estimate that passed the conditioning and sigma checks
  kZeroVelocity,    // the radar stands still (zero-velocity test)
  kTooFewTargets,   // fewer than 3 targets passed the gate, or fewer than 4 agree on a velocity
  kIllConditioned,  // the inliers' directions do not span 3D well enough (cond(H^T H) too high)
  kUncertain,       // a component's standard deviation exceeds its max_sigma_mps
};

const char* to_string(EgoVelocityStatus status) noexcept;

struct EgoVelocity {
  EgoVelocityStatus status = EgoVelocityStatus::kTooFewTargets;
  // The radar's own velocity in the radar frame (m/s). kValid: the fit; kUncertain: the rejected
  // fit, for diagnosis; otherwise zero.
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  // sigma^2 (H^T H)^-1, sigma^2 the inliers' residual sum of squares / (inliers - 3). Noise-free
  // data gives (nearly) zero, so a consumer weighting a filter update adds its own floor. For
  // kZeroVelocity: diag(s^2), s = zero_velocity_threshold_mps / 2 (the threshold as a 2-sigma
  // bound; 0.025 m/s, reve's default, for the defaults).
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  // Targets that agree with the estimate (the static set when valid; for kUncertain and
  // kIllConditioned those of the rejected fit; for kTooFewTargets the best RANSAC count, if any).
  std::uint16_t inliers = 0;
  // The prior, not RANSAC's most-supported hypothesis, decided the inliers (see
  // EgoVelocityConfig::min_prior_inliers).
  bool from_prior = false;
  bool valid() const noexcept {
    return status == EgoVelocityStatus::kValid || status == EgoVelocityStatus::kZeroVelocity;
  }
};

// What the radar's velocity is expected to be (radar frame), and how sure that is: the
// odometry's prediction.
struct VelocityPrior {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity();
};

// Indices into RadarScan::points, in scan order. Every target of the scan is counted exactly
// once: static + dynamic + clutter + gated_out + unlabelled == scan.count, where unlabelled
// targets are those that passed the gate in a scan with no valid estimate: without a velocity
// there is no telling static from moving, so such a scan labels nothing (counts 0).
struct RadarSplit {
  std::array<std::uint16_t, RadarScan::kCapacity> static_targets{};
  std::uint16_t static_count = 0;
  std::array<std::uint16_t, RadarScan::kCapacity> dynamic_targets{};
  std::uint16_t dynamic_count = 0;
  std::uint16_t clutter_count = 0;  // outliers below min_dynamic_snr_db
  std::uint16_t gated_out = 0;      // failed the range/angle/SNR gate (or a non-finite field)

  std::span<const std::uint16_t> static_indices() const noexcept {
    return {static_targets.data(), static_count};
  }
  std::span<const std::uint16_t> dynamic_indices() const noexcept {
    return {dynamic_targets.data(), dynamic_count};
  }
  void clear() noexcept {
    static_count = 0;
    dynamic_count = 0;
    clutter_count = 0;
    gated_out = 0;
  }
};

// Holds its working storage for one full scan, so estimate() never allocates. Not thread-safe:
// one estimator per thread. The generator advances from call to call, so results are a function
// of the seed and the whole input sequence (a replay gives the same results).
class EgoVelocityEstimator {
 public:
  // Throws std::invalid_argument naming the bad field (see validate()).
  explicit EgoVelocityEstimator(const EgoVelocityConfig& config);

  // Estimates the velocity and fills `split` (cleared first).
  //
  // Direction u of a target: its position (x, y, z) / |(x, y, z)|, consistent with the positions
  // that consumers of the split use; the gate reads the polar fields (see RadarTargetGate).
  // Steps: gate; fewer than 3 targets: kTooFewTargets. Zero-velocity test: |v_d| at sorted index
  // floor(3 n / 4) below the threshold gives kZeroVelocity, static = targets with |v_d| below it.
  // Otherwise fewer than 4 gated targets: kTooFewTargets (the noise needs one more than the 3
  // unknowns). RANSAC over iterations() random 3-target samples (samples whose directions are
  // nearly coplanar are skipped but count), keeping the first hypothesis with the most inliers;
  // stops early when all targets agree. Fewer than 4 inliers: kTooFewTargets; no usable sample
  // at all: kIllConditioned. Then least squares over the inliers with the checks above.
  // With a prior, hypotheses inside its gate take precedence (EgoVelocityConfig's prior keys).
  // Static = inliers; dynamic = the other gated targets with snr_db >= min_dynamic_snr_db;
  // clutter = the rest.
  EgoVelocity estimate(const RadarScan& scan, RadarSplit& split,
                       const VelocityPrior* prior = nullptr) noexcept;

  std::size_t iterations() const noexcept { return iterations_; }
  const EgoVelocityConfig& config() const noexcept { return config_; }

 private:
  std::size_t gate(const RadarScan& scan) noexcept;
  EgoVelocity zero_velocity(std::size_t n) noexcept;
  // Picks 3 distinct indices in [0, n), uniformly, from the generator's raw output.
  void sample(std::size_t n, std::size_t out[3]) noexcept;
  // Marks inliers of v in inlier_ and returns their count.
  std::size_t mark_inliers(const Eigen::Vector3d& v, std::size_t n) noexcept;
  std::size_t count_inliers(const Eigen::Vector3d& v, std::size_t n) const noexcept;
  EgoVelocity fit_inliers(std::size_t n) const noexcept;
  void label(const RadarScan& scan, std::size_t n, RadarSplit& split) const noexcept;

  EgoVelocityConfig config_;
  std::size_t iterations_;
  // mt19937_64's output sequence is fixed by the standard, unlike the distributions', so a seed
  // means the same samples with any standard library.
  std::mt19937_64 generator_;

  // The gated targets of the current scan, in scan order.
  std::array<Eigen::Vector3d, RadarScan::kCapacity> direction_;
  std::array<double, RadarScan::kCapacity> doppler_;  // v_d
  std::array<std::uint16_t, RadarScan::kCapacity> scan_index_;
  std::array<double, RadarScan::kCapacity> scratch_;  // |v_d|, reordered by the percentile
  std::array<bool, RadarScan::kCapacity> inlier_;
};

}  // namespace lrodom::core
