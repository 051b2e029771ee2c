#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tools/sim/radar/radar_geometry.hpp"

namespace lrodom::sim {
namespace {

Eigen::Quaterniond yaw(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

TEST(RadarGeometry, VelocityIncludesLeverArmAndRotatesIntoRadarFrame) {
  // Body heading along world y at 2 m/s, turning left at 0.5 rad/s; radar 1 m ahead of the body
  // origin, looking to the body's left.
  BodyState body;
  body.position = Eigen::Vector3d(5, 6, 0);
  body.orientation = yaw(std::numbers::pi / 2);
  body.velocity = Eigen::Vector3d(0, 2, 0);
  body.angular_velocity = Eigen::Vector3d(0, 0, 0.5);
  Eigen::Isometry3d radar_in_body = Eigen::Isometry3d::Identity();
  radar_in_body.translation() = Eigen::Vector3d(1, 0, 0);
  radar_in_body.linear() = yaw(std::numbers::pi / 2).toRotationMatrix();

  const RadarMotion m = radar_motion(body, radar_in_body);
  // In the body frame: forward 2 m/s plus w x t = (0, 0.5, 0). The radar's x is the body's y and
  // its y the body's -x, so that is (0.5, -2, 0) in the radar frame.
  EXPECT_NEAR(m.velocity.x(), 0.5, 1e-12);
  EXPECT_NEAR(m.velocity.y(), -2.0, 1e-12);
  EXPECT_NEAR(m.velocity.z(), 0.0, 1e-12);
  // The radar sits 1 m along the body's x, which is world y; it looks along world -x.
  EXPECT_TRUE(m.world_from_radar.translation().isApprox(Eigen::Vector3d(5, 7, 0), 1e-12));
  EXPECT_TRUE((m.world_from_radar.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d(-1, 0, 0), 1e-12));
}

TEST(RadarGeometry, SphericalMatchesTheDriversConvention) {
  const Spherical s{10.0, 0.3, -0.1};
  const Eigen::Vector3d p = from_spherical(s);
  EXPECT_NEAR(p.x(), 10.0 * std::cos(-0.1) * std::cos(0.3), 1e-12);
  EXPECT_NEAR(p.y(), 10.0 * std::cos(-0.1) * std::sin(0.3), 1e-12);
  EXPECT_NEAR(p.z(), 10.0 * std::sin(-0.1), 1e-12);
  const Spherical back = to_spherical(p);
  EXPECT_NEAR(back.range_m, 10.0, 1e-12);
  EXPECT_NEAR(back.azimuth_rad, 0.3, 1e-12);
  EXPECT_NEAR(back.elevation_rad, -0.1, 1e-12);
}

TEST(RadarGeometry, ApproachingIsNegative) {
  // Radar moving forward at 3 m/s towards a static point straight ahead.
  EXPECT_NEAR(radial_speed({10, 0, 0}, Eigen::Vector3d::Zero(), {3, 0, 0}), -3.0, 1e-12);
  // A point abeam does not change its range to first order.
  EXPECT_NEAR(radial_speed({0, 10, 0}, Eigen::Vector3d::Zero(), {3, 0, 0}), 0.0, 1e-12);
  // A target receding at 1 m/s from a static radar.
  EXPECT_NEAR(radial_speed({0, 0, 4}, {0, 0, 1}, Eigen::Vector3d::Zero()), 1.0, 1e-12);
}

}  // namespace
}  // namespace lrodom::sim
