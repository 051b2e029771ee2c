// radar_point_covariance against covariances worked out by hand from the paper's model.

#include <gtest/gtest.h>

#include <cmath>

#include "core/radar/radar_noise_model.hpp"
#include "test/core/radar/radar_scene.hpp"

namespace lrodom::core {
namespace {

using test::kDeg;
using test::make_target;

// The model's spreads at range r, from the paper's numbers (not from RadarNoiseModel).
struct Spreads {
  double range, lateral, vertical;
};
Spreads paper_spreads(double r) {
  return {0.00215 * r, std::sin(0.5 * kDeg) * r, std::sin(1.0 * kDeg) * r};
}

RadarPoint at(double range_m, double azimuth_rad, double elevation_rad) {
  return make_target(range_m, azimuth_rad, elevation_rad, Eigen::Vector3d::Zero());
}

TEST(RadarPointCovariance, DefaultsAreThePapers) {
  const RadarNoiseModel m;
  EXPECT_DOUBLE_EQ(m.range_sigma_per_m, 0.00215);
  EXPECT_NEAR(m.azimuth_sigma_sin, 0.0087265, 1e-7);    // sin(0.5 deg)
  EXPECT_NEAR(m.elevation_sigma_sin, 0.0174524, 1e-7);  // sin(1 deg)
}

TEST(RadarPointCovariance, StraightAheadIsDiagonalInXyz) {
  const RadarPoint p{20.0f, 0.0f, 0.0f, 20.0f, 0.0f, 0.0f, 0.0f, 0.0f, 20.0f};
  const Eigen::Matrix3d c = radar_point_covariance(p, RadarNoiseModel{});
  const Spreads s = paper_spreads(20.0);
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected.diagonal() << s.range * s.range, s.lateral * s.lateral, s.vertical * s.vertical;
  EXPECT_TRUE(c.isApprox(expected, 1e-12)) << c;
  EXPECT_NEAR(c(0, 0), 0.043 * 0.043, 1e-12);  // 0.00215 * 20 m = 4.3 cm
}

TEST(RadarPointCovariance, NinetyDegreesLeftHasRangeAlongY) {
  const RadarPoint p{0.0f, 10.0f, 0.0f, 10.0f, static_cast<float>(90 * kDeg),
                     0.0f, 0.0f,  0.0f, 20.0f};
  const Eigen::Matrix3d c = radar_point_covariance(p, RadarNoiseModel{});
  const Spreads s = paper_spreads(10.0);
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  // Range along y, the lateral (azimuth) axis along -x, vertical along z.
  expected.diagonal() << s.lateral * s.lateral, s.range * s.range, s.vertical * s.vertical;
  EXPECT_TRUE(c.isApprox(expected, 1e-12)) << c;
}

TEST(RadarPointCovariance, ElevatedPointMixesRangeAndVertical) {
  // Azimuth 0, elevation 30 deg: range axis (cos 30, 0, sin 30), vertical (-sin 30, 0, cos 30).
  const double r = 40.0;
  const RadarPoint p = at(r, 0.0, 30 * kDeg);
  const Eigen::Matrix3d c = radar_point_covariance(p, RadarNoiseModel{});
  const Spreads s = paper_spreads(r);
  const double co = std::cos(30 * kDeg), si = std::sin(30 * kDeg);
  const double r2 = s.range * s.range, e2 = s.vertical * s.vertical, a2 = s.lateral * s.lateral;
  const double tol = 1e-6 * e2;  // the point's position is stored as float
  EXPECT_NEAR(c(0, 0), r2 * co * co + e2 * si * si, tol);
  EXPECT_NEAR(c(2, 2), r2 * si * si + e2 * co * co, tol);
  EXPECT_NEAR(c(0, 2), (r2 - e2) * si * co, tol);
  EXPECT_NEAR(c(1, 1), a2, tol);
  EXPECT_NEAR(c(0, 1), 0.0, tol);
  EXPECT_NEAR(c(1, 2), 0.0, tol);
}

TEST(RadarPointCovariance, TraceAndEigenvaluesDoNotDependOnDirection) {
  for (double az : {-55.0, -20.0, 0.0, 35.0, 70.0, 135.0}) {
    for (double el : {-25.0, -3.0, 0.0, 12.0, 40.0}) {
      const double r = 30.0;
      const RadarPoint p = at(r, az * kDeg, el * kDeg);
      const Eigen::Matrix3d c = radar_point_covariance(p, RadarNoiseModel{});
      const Spreads s = paper_spreads(r);
      const double trace = s.range * s.range + s.lateral * s.lateral + s.vertical * s.vertical;
      EXPECT_NEAR(c.trace(), trace, 1e-6 * trace) << az << " " << el;
      EXPECT_TRUE(c.isApprox(c.transpose(), 1e-15));
      // The line of sight is an eigenvector with the range variance.
      const Eigen::Vector3d along = Eigen::Vector3d(p.x, p.y, p.z).normalized();
      EXPECT_TRUE((c * along).isApprox(s.range * s.range * along, 1e-6)) << az << " " << el;
    }
  }
}

TEST(RadarPointCovariance, GrowsWithRangeSquared) {
  const RadarNoiseModel m;
  const Eigen::Matrix3d near = radar_point_covariance(at(5.0, 10 * kDeg, 5 * kDeg), m);
  const Eigen::Matrix3d far = radar_point_covariance(at(50.0, 10 * kDeg, 5 * kDeg), m);
  EXPECT_TRUE(far.isApprox(100.0 * near, 1e-5));
}

TEST(RadarPointCovariance, PointAtTheOriginHasNoSpread) {
  const RadarPoint p{};
  EXPECT_TRUE(radar_point_covariance(p, RadarNoiseModel{}).isZero(0.0));
}

}  // namespace
}  // namespace lrodom::core
