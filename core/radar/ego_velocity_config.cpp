#include "core/radar/ego_velocity_config.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/common/radar_scan.hpp"

namespace lrodom::core {
namespace {

[[noreturn]] void reject(const char* field, double value, const char* allowed) {
  char text[256];
  std::snprintf(text, sizeof text, "%s: %g is %s", field, value, allowed);
  throw std::invalid_argument(text);
}

void require(bool ok, const char* field, double value, const char* allowed) {
  if (!ok) reject(field, value, allowed);
}

}  // namespace

std::size_t ransac_iterations(double outlier_probability, double success_probability) noexcept {
  const double all_inliers = std::pow(1.0 - outlier_probability, 3);
  if (all_inliers >= 1.0) return 1;  // no outliers: any sample is good
  const double n = std::log(1.0 - success_probability) / std::log(1.0 - all_inliers);
  if (!(n >= 1.0)) return 1;
  if (n >= static_cast<double>(kMaxRansacIterations) + 1.0) return kMaxRansacIterations + 1;
  return static_cast<std::size_t>(n);  // truncation, as reve does
}

void validate(const EgoVelocityConfig& c) {
  const RadarTargetGate& g = c.gate;
  require(std::isfinite(g.min_range_m) && g.min_range_m >= 0.0, "gate.min_range_m", g.min_range_m,
          "not a range (finite, >= 0 m)");
  require(std::isfinite(g.max_range_m) && g.max_range_m > g.min_range_m, "gate.max_range_m",
          g.max_range_m, "not above gate.min_range_m (finite)");
  require(g.max_abs_azimuth_rad > 0.0 && g.max_abs_azimuth_rad <= std::numbers::pi,
          "gate.max_abs_azimuth_rad", g.max_abs_azimuth_rad, "outside (0, pi] rad");
  require(g.max_abs_elevation_rad > 0.0 && g.max_abs_elevation_rad <= std::numbers::pi / 2.0,
          "gate.max_abs_elevation_rad", g.max_abs_elevation_rad, "outside (0, pi/2] rad");
  require(std::isfinite(g.min_snr_db), "gate.min_snr_db", g.min_snr_db, "not finite (dB)");
  require(std::isfinite(c.inlier_threshold_mps) && c.inlier_threshold_mps > 0.0,
          "inlier_threshold_mps", c.inlier_threshold_mps, "not a speed (finite, > 0 m/s)");
  require(c.outlier_probability >= 0.0 && c.outlier_probability < 1.0, "outlier_probability",
          c.outlier_probability, "outside [0, 1)");
  require(c.success_probability > 0.0 && c.success_probability < 1.0, "success_probability",
          c.success_probability, "outside (0, 1)");
  if (ransac_iterations(c.outlier_probability, c.success_probability) > kMaxRansacIterations) {
    char allowed[128];
    std::snprintf(allowed, sizeof allowed,
                  "too high with success_probability %g: more than %zu RANSAC iterations",
                  c.success_probability, kMaxRansacIterations);
    reject("outlier_probability", c.outlier_probability, allowed);
  }
  require(std::isfinite(c.zero_velocity_threshold_mps) && c.zero_velocity_threshold_mps >= 0.0,
          "zero_velocity_threshold_mps", c.zero_velocity_threshold_mps,
          "not a speed (finite, >= 0 m/s; 0 turns the test off)");
  require(std::isfinite(c.max_condition_number) && c.max_condition_number >= 1.0,
          "max_condition_number", c.max_condition_number, "not a condition number (finite, >= 1)");
  static constexpr const char* kSigmaFields[3] = {"max_sigma_mps.x", "max_sigma_mps.y",
                                                  "max_sigma_mps.z"};
  for (int i = 0; i < 3; ++i) {
    require(c.max_sigma_mps[i] > 0.0, kSigmaFields[i], c.max_sigma_mps[i],
            "not a standard deviation (> 0 m/s; inf turns the check off)");
  }
  require(!std::isnan(c.min_dynamic_snr_db), "min_dynamic_snr_db", c.min_dynamic_snr_db,
          "not a number (dB)");
  require(c.prior_gate_sq > 0.0, "prior_gate_sq", c.prior_gate_sq,
          "not a chi-square bound (> 0; inf turns the prior off)");
  // The fit needs 4 inliers (one more than the 3 unknowns, for its noise).
  require(c.min_prior_inliers >= 4 && c.min_prior_inliers <= RadarScan::kCapacity,
          "min_prior_inliers", static_cast<double>(c.min_prior_inliers), "outside 4..256");
}

}  // namespace lrodom::core
