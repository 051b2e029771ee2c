// RANSAC iteration counts against hand computation, and config validation messages.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/radar/ego_velocity.hpp"
#include "core/radar/ego_velocity_config.hpp"

namespace lrodom::core {
namespace {

TEST(RansacIterations, DefaultsGive37) {
  // log(1e-4) / log(1 - 0.6^3) = -9.21034 / -0.24335 = 37.85, truncated.
  EXPECT_EQ(ransac_iterations(0.4, 0.9999), 37u);
  EXPECT_EQ(EgoVelocityEstimator(EgoVelocityConfig{}).iterations(), 37u);
}

TEST(RansacIterations, OtherHandCases) {
  // log(0.01) / log(1 - 0.5^3) = -4.60517 / -0.13353 = 34.49.
  EXPECT_EQ(ransac_iterations(0.5, 0.99), 34u);
  // log(0.01) / log(1 - 0.7^3) = -4.60517 / -0.42007 = 10.96.
  EXPECT_EQ(ransac_iterations(0.3, 0.99), 10u);
  // No outliers: one sample is enough.
  EXPECT_EQ(ransac_iterations(0.0, 0.9999), 1u);
  EXPECT_GT(ransac_iterations(0.95, 0.9999), kMaxRansacIterations);
}

std::string rejection(const EgoVelocityConfig& c) {
  try {
    EgoVelocityEstimator estimator(c);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(EgoVelocityConfig, DefaultsAreAccepted) {
  EXPECT_EQ(rejection(EgoVelocityConfig{}), "accepted");
}

TEST(EgoVelocityConfig, ErrorsNameTheField) {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    void (*mutate)(EgoVelocityConfig&);
    const char* field;
  };
  const Case cases[] = {
      {[](EgoVelocityConfig& c) { c.gate.min_range_m = -1.0; }, "gate.min_range_m: -1 is"},
      {[](EgoVelocityConfig& c) { c.gate.max_range_m = 0.1; }, "gate.max_range_m: 0.1 is"},
      {[](EgoVelocityConfig& c) { c.gate.max_abs_azimuth_rad = 0.0; }, "gate.max_abs_azimuth_rad"},
      {[](EgoVelocityConfig& c) { c.gate.max_abs_elevation_rad = 2.0; },
       "gate.max_abs_elevation_rad"},
      {[](EgoVelocityConfig& c) { c.gate.min_snr_db = nan; }, "gate.min_snr_db"},
      {[](EgoVelocityConfig& c) { c.inlier_threshold_mps = 0.0; }, "inlier_threshold_mps"},
      {[](EgoVelocityConfig& c) { c.outlier_probability = 1.0; }, "outlier_probability: 1 is"},
      {[](EgoVelocityConfig& c) { c.outlier_probability = 0.95; }, "outlier_probability: 0.95"},
      {[](EgoVelocityConfig& c) { c.success_probability = 1.0; }, "success_probability"},
      {[](EgoVelocityConfig& c) { c.zero_velocity_threshold_mps = -0.1; },
       "zero_velocity_threshold_mps"},
      {[](EgoVelocityConfig& c) { c.max_condition_number = 0.5; }, "max_condition_number"},
      {[](EgoVelocityConfig& c) { c.max_sigma_mps.y() = 0.0; }, "max_sigma_mps.y"},
      {[](EgoVelocityConfig& c) { c.min_dynamic_snr_db = nan; }, "min_dynamic_snr_db"},
  };
  for (const Case& k : cases) {
    EgoVelocityConfig c;
    k.mutate(c);
    const std::string message = rejection(c);
    EXPECT_EQ(message.rfind(k.field, 0), 0u) << message;
  }
}

}  // namespace
}  // namespace lrodom::core
