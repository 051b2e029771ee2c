#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tools/sim/lidar/lidar_return_model.hpp"

namespace lrodom::sim {
namespace {

TEST(LidarReturnModel, DropoutFollowsTheDocumentedRule) {
  const LidarReturnModelConfig c;  // scale 0.02
  EXPECT_NEAR(dropout_probability(c, 2, 1.0), std::exp(-1.0), 1e-12);
  EXPECT_NEAR(dropout_probability(c, 10, 1.0), std::exp(-5.0), 1e-12);
  // Asphalt seen by the -3 deg laser on flat ground: cos(incidence) = sin(3 deg).
  EXPECT_NEAR(dropout_probability(c, 20, std::sin(3.0 * std::numbers::pi / 180.0)),
              std::exp(-0.2 * std::sin(3.0 * std::numbers::pi / 180.0) / 0.02), 1e-12);
  EXPECT_LT(dropout_probability(c, 100, 1.0), 1e-20);
  EXPECT_DOUBLE_EQ(dropout_probability(c, 200, 0.01), 0.0);  // retro-reflector
  EXPECT_DOUBLE_EQ(dropout_probability(c, 0, 1.0), 1.0);
}

TEST(LidarReturnModel, DarkerAndMoreGrazingDropsMore) {
  const LidarReturnModelConfig c;
  EXPECT_GT(dropout_probability(c, 5, 1.0), dropout_probability(c, 50, 1.0));
  EXPECT_GT(dropout_probability(c, 50, 0.05), dropout_probability(c, 50, 0.9));
}

TEST(LidarReturnModel, DropoutsOffNeverDrop) {
  LidarReturnModelConfig c;
  c.dropouts = false;
  EXPECT_DOUBLE_EQ(dropout_probability(c, 0, 0.0), 0.0);
}

TEST(LidarReturnModel, ReflectivityFallsMildlyWithIncidence) {
  const LidarReturnModelConfig c;  // falloff 0.3
  EXPECT_EQ(reported_reflectivity(c, 100, 1.0), 100);
  EXPECT_EQ(reported_reflectivity(c, 100, 0.5), 85);
  EXPECT_EQ(reported_reflectivity(c, 100, 0.0), 70);
  EXPECT_EQ(reported_reflectivity(c, 255, 1.0), 255);
}

}  // namespace
}  // namespace lrodom::sim
