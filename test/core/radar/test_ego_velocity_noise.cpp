// Monte Carlo: with Gaussian Doppler noise, the estimate is unbiased, its spread matches the
// theoretical sigma^2 (H^T H)^-1 of the true geometry, and the covariance the estimator reports
// agrees with the spread it actually has.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>
#include <string>

#include "core/radar/ego_velocity.hpp"
#include "test/core/radar/radar_scene.hpp"

namespace lrodom::core {
namespace {

using test::add_static_grid;
using test::kDeg;
using test::make_target;
using test::push;

TEST(EgoVelocityNoise, ReportedCovarianceMatchesTheSpread) {
  const Eigen::Vector3d truth(1.2, -0.3, 0.05);
  constexpr double kSigma = 0.05;
  constexpr int kScans = 2000;

  RadarScan clean;
  add_static_grid(clean, truth);
  // Six movers, rejected as outliers, so the fit sees the 30 static targets only.
  for (int k = 0; k < 6; ++k) {
    push(clean, make_target(12.0 + 3.0 * k, (-35.0 + 14.0 * k) * kDeg, (k % 3 - 1) * 8.0 * kDeg,
                            truth, Eigen::Vector3d(2.5 + 0.4 * k, 1.5, 0.0), 25.0));
  }
  // Theory from the true geometry: (H^T H)^-1 sigma^2, H the static targets' directions.
  Eigen::Matrix3d hth = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < 30; ++i) {
    const RadarPoint& p = clean.points[i];
    const Eigen::Vector3d u = Eigen::Vector3d(p.x, p.y, p.z).normalized();
    hth += u * u.transpose();
  }
  const Eigen::Matrix3d theory = kSigma * kSigma * hth.inverse();

  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> noise(0.0, kSigma);
  Eigen::Vector3d error_sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d error_outer_sum = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d reported_sum = Eigen::Matrix3d::Zero();
  int valid = 0;
  int movers_missed = 0;     // movers labelled static
  int statics_rejected = 0;  // static targets outside the inlier threshold
  for (int s = 0; s < kScans; ++s) {
    RadarScan scan = clean;
    for (std::size_t i = 0; i < scan.count; ++i) {
      scan.points[i].radial_speed_mps += static_cast<float>(noise(rng));
    }
    RadarSplit split;
    const EgoVelocity e = estimator.estimate(scan, split);
    if (e.status != EgoVelocityStatus::kValid) continue;
    ++valid;
    const Eigen::Vector3d error = e.velocity - truth;
    error_sum += error;
    error_outer_sum += error * error.transpose();
    reported_sum += e.covariance;
    for (std::uint16_t index : split.static_indices()) movers_missed += index >= 30 ? 1 : 0;
    statics_rejected += 30 - split.static_count;
  }
  ASSERT_EQ(valid, kScans);
  EXPECT_EQ(movers_missed, 0);  // movers are 1 m/s or more off
  // Noise beyond the 3-sigma threshold rejects 0.27 % of the static targets (the fit's own
  // error adds a little): they come out as dynamic, a cost of any fixed threshold.
  EXPECT_LT(statics_rejected, kScans * 30 / 100);

  const Eigen::Vector3d mean = error_sum / valid;
  const Eigen::Matrix3d spread =
      error_outer_sum / valid - mean * mean.transpose();  // sample covariance of the estimates
  const Eigen::Matrix3d reported = reported_sum / valid;
  for (int a = 0; a < 3; ++a) {
    // Unbiased: the mean error within 4 standard errors.
    EXPECT_LT(std::abs(mean[a]), 4.0 * std::sqrt(theory(a, a) / valid)) << a;
    // The 3-sigma inlier threshold trims the noise a little, so allow 15 %.
    EXPECT_NEAR(spread(a, a) / theory(a, a), 1.0, 0.15) << a;
    EXPECT_NEAR(reported(a, a) / spread(a, a), 1.0, 0.15) << a;
    EXPECT_NEAR(reported(a, a) / theory(a, a), 1.0, 0.15) << a;
  }
  // The off-diagonal terms too, relative to the matrix's size.
  EXPECT_LT((reported - spread).norm() / spread.norm(), 0.15) << reported << "\n" << spread;
  // For the record (gtest XML output): the measured ratios.
  for (int a = 0; a < 3; ++a) {
    const std::string axis(1, "xyz"[a]);
    RecordProperty("spread_over_theory_" + axis, std::to_string(spread(a, a) / theory(a, a)));
    RecordProperty("reported_over_spread_" + axis, std::to_string(reported(a, a) / spread(a, a)));
  }
  RecordProperty("statics_rejected_share", std::to_string(statics_rejected / (30.0 * kScans)));
}

}  // namespace
}  // namespace lrodom::core
