// The built-in scenarios against what they promise (config/scenarios/README.md), checked with
// geometry of the test's own rather than the world's ray casting (used only for the tunnel's walls,
// where the built solids are the point).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <variant>

#include "scenario_files.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::sim::test {
namespace {

constexpr double kHalfWidth = 0.6;    // m, the vehicle's half-width
constexpr double kBodyTop = 2.4;      // m above the ground: the LiDAR on the roof, with a margin
constexpr double kBodyBottom = 0.05;  // m above the ground (kerbs are taller than this)

double seconds(core::TimeNs ns) { return core::to_seconds(ns); }

// Motion time by hand: each smoothstep ramp covers cruise * ramp / 2 at half speed on average.
double expected_duration(double length, double cruise, double ramp, double standstills) {
  const double cruise_distance = length - 2.0 * cruise * ramp / 2.0;
  return standstills + 2.0 * ramp + cruise_distance / cruise;
}

bool overlaps(double a0, double a1, double b0, double b1) { return a0 <= b1 && b0 <= a1; }

// Whether the vehicle's footprint at `p` (the IMU, 0.35 m above the ground) touches the solid.
bool touches(const Shape& shape, const Eigen::Vector3d& p) {
  const double ground = p.z() - 0.35;
  const double z0 = ground + kBodyBottom;
  const double z1 = ground + kBodyTop;
  if (const auto* box = std::get_if<OrientedBox>(&shape)) {
    const double dx = p.x() - box->center.x();
    const double dy = p.y() - box->center.y();
    const double lx = box->cos_yaw * dx + box->sin_yaw * dy;
    const double ly = -box->sin_yaw * dx + box->cos_yaw * dy;
    return std::abs(lx) <= box->half_size.x() + kHalfWidth &&
           std::abs(ly) <= box->half_size.y() + kHalfWidth &&
           overlaps(z0, z1, box->center.z() - box->half_size.z(),
                    box->center.z() + box->half_size.z());
  }
  if (const auto* c = std::get_if<Cylinder>(&shape)) {
    return std::hypot(p.x() - c->base.x(), p.y() - c->base.y()) <= c->radius + kHalfWidth &&
           overlaps(z0, z1, c->base.z(), c->base.z() + c->height);
  }
  const auto& e = std::get<Ellipsoid>(shape);
  const double ex = (p.x() - e.center.x()) / (e.radii.x() + kHalfWidth);
  const double ey = (p.y() - e.center.y()) / (e.radii.y() + kHalfWidth);
  return ex * ex + ey * ey <= 1.0 &&
         overlaps(z0, z1, e.center.z() - e.radii.z(), e.center.z() + e.radii.z());
}

// The time the vehicle first comes within `radius` of (x, y), seconds after the start; -1 if never.
double time_near(const Scenario& s, double x, double y, double radius) {
  for (core::TimeNs t = s.start_ns; t <= s.end_ns; t += 100'000'000) {
    const Eigen::Vector3d p = s.trajectory.state(t).position;
    if (std::hypot(p.x() - x, p.y() - y) <= radius) return seconds(t - s.start_ns);
  }
  return -1.0;
}

TEST(BuiltinScenarios, AreTheTwelve) {
  EXPECT_EQ(builtin_scenario_names(),
            (std::vector<std::string>{"carpark", "carpark-deleted", "carpark-fast",
                                      "carpark-fast-radar-phase", "carpark-long", "garden",
                                      "garden-deleted", "smoke", "smoke-partial", "tunnel",
                                      "tunnel-radar-phase", "tunnel-smoke"}));
}

TEST(BuiltinScenarios, TheRadarPhaseRunsMoveOnlyTheRadarsClock) {
  for (const std::string base : {"tunnel", "carpark-fast"}) {
    const auto phased = load_scenario(base + "-radar-phase");
    const auto plain = load_scenario(base);
    EXPECT_EQ(phased->radar.clock.offset_ns, 20'000'000) << base;
    EXPECT_EQ(plain->radar.clock.offset_ns, 0) << base;
    EXPECT_EQ(phased->radar.clock.drift_ppm, plain->radar.clock.drift_ppm) << base;
    EXPECT_EQ(phased->end_ns, plain->end_ns) << base;
    EXPECT_EQ(phased->lidar.sim.clock.offset_ns, plain->lidar.sim.clock.offset_ns) << base;
  }
}

TEST(BuiltinScenarios, CarparkFastIsDrivenAtCarSpeeds) {
  const auto s = load_scenario("carpark-fast");
  // Two laps, each 2 * 58 + 2 * 22 m of straights and four quarter circles of 12 m: 235.4 m.
  EXPECT_NEAR(s->trajectory.length_m(), 2 * (2 * 58.0 + 2 * 22.0 + 2 * std::numbers::pi * 12.0),
              1.0);
  double top = 0.0, lateral = 0.0;
  for (core::TimeNs t = s->start_ns; t < s->end_ns; t += 20'000'000) {
    const BodyState b = s->trajectory.state(t);
    top = std::max(top, b.velocity.norm());
    if (b.velocity.norm() < 1.0) continue;
    const Eigen::Vector3d along = b.velocity.normalized();
    lateral = std::max(lateral, (b.acceleration - b.acceleration.dot(along) * along).norm());
  }
  EXPECT_NEAR(top, 12.0, 1e-3);
  // 6.5 m/s round 12 m: 3.5 m/s^2 (the spline through the rounded corners adds a little).
  EXPECT_GT(lateral, 3.3);
  EXPECT_LT(lateral, 4.0);
}

TEST(BuiltinScenarios, TunnelSmokeSlugFillsTheTunnelMidDrive) {
  const auto s = load_scenario("tunnel-smoke");
  ASSERT_EQ(s->smoke.size(), 1u);
  // Looking 10 m ahead through the slug (1 1/m): an optical depth of 10 at 30 s, inside it;
  // none at 15 s (the vehicle behind it) or at 45 s (past it).
  const auto depth_ahead = [&](double seconds) {
    const core::TimeNs t = s->start_ns + static_cast<core::TimeNs>(seconds * 1e9);
    const BodyState b = s->trajectory.state(t);
    const Ray ray{b.position.cast<float>() + Eigen::Vector3f(0, 0, 1.5f),
                  (b.orientation * Eigen::Vector3d::UnitX()).cast<float>()};
    return s->smoke.optical_depth(ray, 0.0, 10.0, t);
  };
  EXPECT_NEAR(depth_ahead(30.0), 10.0, 1e-6);
  EXPECT_EQ(depth_ahead(15.0), 0.0);
  EXPECT_EQ(depth_ahead(45.0), 0.0);
}

TEST(BuiltinScenarios, TunnelIsDrivenAtRoadSpeedUnderItsCeiling) {
  const auto s = load_scenario("tunnel");
  // 410.4 m along the right lane to the curve's vertex less its 89.1 m tangent, the 175.4 m arc
  // (401.75 m radius, 25.0 deg), 63.3 m of the second straight.
  const double length = s->trajectory.length_m();
  EXPECT_NEAR(length, 560.0, 1.0);
  // The file's speed plan: standstills of 3 s, a 6 s start to 12 m/s (36 m), 15 m/s from 150 m
  // (4 s, 54 m), 10 m/s from 260 m (5 s, 62.5 m), 13 m/s from 430 m (4 s, 46 m), a 6 s stop
  // from 13 m/s (39 m).
  const double duration = 3 + 6 + (150 - 36) / 12.0 + 4 + (260 - 204) / 15.0 + 5 +
                          (430 - 322.5) / 10.0 + 4 + (length - 39 - 476) / 13.0 + 6 + 3;
  EXPECT_NEAR(seconds(s->end_ns - s->start_ns), duration, 1e-3);
  const BodyState fastest = s->trajectory.state(s->start_ns + 25'000'000'000);
  EXPECT_NEAR(fastest.velocity.norm(), 15.0, 1e-6);
  // At 30 s the vehicle is inside: the ceiling's underside 6 m up, the walls 5.15 m - 0.15 m
  // either side of the centre line, the vehicle 1.75 m right of it.
  const BodyState inside = s->trajectory.state(s->start_ns + 30'000'000'000);
  const Eigen::Vector3f at = inside.position.cast<float>();
  const auto up = s->world.cast(Ray{at, Eigen::Vector3f::UnitZ()}, 50.0f);
  ASSERT_TRUE(up.has_value());
  EXPECT_NEAR(up->distance, 6.0f - at.z(), 0.01f);
  const Eigen::Vector3f left = (inside.orientation * Eigen::Vector3d::UnitY()).cast<float>();
  const auto wall = s->world.cast(Ray{at, left}, 50.0f);
  ASSERT_TRUE(wall.has_value());
  EXPECT_NEAR(wall->distance, 5.0f + 1.75f, 0.05f);
  EXPECT_EQ(s->objects.objects().size(), 3u);  // oncoming cars
}

TEST(BuiltinScenarios, PathLengthsAndDurations) {
  struct Expected {
    const char* name;
    double min_m, max_m, cruise;
  };
  for (const Expected& e : {Expected{"carpark", 240, 260, 1.0}, Expected{"garden", 320, 360, 1.2},
                            Expected{"carpark-long", 735, 760, 1.0}}) {
    SCOPED_TRACE(e.name);
    const auto s = load_scenario(e.name);
    const double length = s->trajectory.length_m();
    EXPECT_GE(length, e.min_m);
    EXPECT_LE(length, e.max_m);
    EXPECT_NEAR(seconds(s->end_ns - s->start_ns), expected_duration(length, e.cruise, 3.0, 10.0),
                1e-3);
    EXPECT_EQ(s->end_ns, s->trajectory.end_ns());
  }
}

TEST(BuiltinScenarios, CarparkLoopIsClosed) {
  for (const char* name : {"carpark", "carpark-long"}) {
    SCOPED_TRACE(name);
    const auto loop = load_scenario(name);
    EXPECT_LT((loop->trajectory.state(loop->start_ns).position -
               loop->trajectory.state(loop->end_ns).position)
                  .norm(),
              1e-6);
  }
  const auto s = load_scenario("carpark");
  EXPECT_GE(s->objects.objects().size(), 4u);  // 3..5 pedestrians and a car
  EXPECT_LE(s->objects.objects().size(), 6u);
}

TEST(BuiltinScenarios, DeletionIs25SecondsInsideTheMotion) {
  for (const char* name : {"carpark-deleted", "garden-deleted"}) {
    SCOPED_TRACE(name);
    const auto s = load_scenario(name);
    ASSERT_EQ(s->lidar.deleted.size(), 1u);
    const TimeWindow w = s->lidar.deleted[0];
    EXPECT_EQ(w.end_ns - w.begin_ns, 25 * core::kNsPerSec);
    // Motion: after the 5 s start standstill, before the 5 s end standstill.
    EXPECT_GT(w.begin_ns, s->trajectory.start_ns() + 5 * core::kNsPerSec);
    EXPECT_LT(w.end_ns, s->trajectory.end_ns() - 5 * core::kNsPerSec);
    // Roughly in the middle: neither window edge in the first or last quarter of the run.
    const core::TimeNs quarter = (s->end_ns - s->start_ns) / 4;
    EXPECT_GT(w.begin_ns, s->start_ns + quarter);
    EXPECT_LT(w.end_ns, s->end_ns - quarter);
  }
}

TEST(BuiltinScenarios, NoSolidOnTheRoute) {
  for (const std::string& name : builtin_scenario_names()) {
    SCOPED_TRACE(name);
    const auto s = load_scenario(name);
    const Trajectory& trajectory = s->trajectory;
    // Every 0.5 m at cruise speed (closer on the ramps).
    const double cruise = name.starts_with("garden") ? 1.2 : 1.0;
    const auto step = static_cast<core::TimeNs>(0.5 / cruise * 1e9);
    int hits = 0;
    for (core::TimeNs t = trajectory.start_ns(); t <= trajectory.end_ns(); t += step) {
      const Eigen::Vector3d p = trajectory.state(t).position;
      const auto solids = s->world.solids();
      for (std::size_t i = 0; i < solids.size(); ++i) {
        if (touches(solids[i].shape, p) && hits++ < 5) {
          ADD_FAILURE() << "solid " << i << " at " << p.transpose() << " t "
                        << seconds(t - s->start_ns);
        }
      }
    }
    EXPECT_EQ(hits, 0);
  }
}

TEST(BuiltinScenarios, SmokePlumesSitOnTheRouteWhenTheVehiclePasses) {
  const auto s = load_scenario("smoke");
  ASSERT_EQ(s->smoke.size(), 2u);
  // Where the YAML's comments say the vehicle is, at the times they give (within 1 s).
  EXPECT_NEAR(time_near(*s, 41, 0, 0.2), 68.8, 1.0);
  EXPECT_NEAR(time_near(*s, -10, 23, 0.2), 141.1, 1.0);
  // The LiDAR (2.15 m up) inside plume A at its peak, as it passes.
  const core::TimeNs pass = s->start_ns + 68'800'000'000;
  const Eigen::Vector3d lidar = s->trajectory.state(pass).position + Eigen::Vector3d(0, 0, 1.8);
  const Ray up{lidar.cast<float>(), Eigen::Vector3f::UnitZ()};
  EXPECT_GT(s->smoke.optical_depth(up, 0.0, 0.5, pass), 0.2);  // 0.5 m of 0.6 1/m smoke
}

TEST(BuiltinScenarios, PartialPlumeStaysBesideTheRoute) {
  const auto s = load_scenario("smoke-partial");
  ASSERT_EQ(s->smoke.size(), 1u);
  const double pass_s = time_near(*s, -41, 0, 0.2);
  const core::TimeNs pass = s->start_ns + static_cast<core::TimeNs>(pass_s * 1e9);
  const Eigen::Vector3f lidar =
      (s->trajectory.state(pass).position + Eigen::Vector3d(0, 0, 1.8)).cast<float>();
  // West (the vehicle's right, heading south) is smoky, east (its left) is clear.
  const double west =
      s->smoke.optical_depth(Ray{lidar, -Eigen::Vector3f::UnitX()}, 0.0, 20.0, pass);
  const double east = s->smoke.optical_depth(Ray{lidar, Eigen::Vector3f::UnitX()}, 0.0, 20.0, pass);
  EXPECT_GT(west, 3.0);
  EXPECT_EQ(east, 0.0);
  EXPECT_EQ(s->smoke.optical_depth(Ray{lidar, Eigen::Vector3f::UnitZ()}, 0.0, 0.1, pass), 0.0);
}

TEST(BuiltinScenarios, ResolvedYamlRoundTrips) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "lrodom_resolved_scenario.yaml").string();
  for (const std::string& name : builtin_scenario_names()) {
    SCOPED_TRACE(name);
    const auto first = load_scenario(name);
    std::ofstream(path) << first->resolved_yaml;
    const auto second = load_scenario(path);
    EXPECT_EQ(second->resolved_yaml, first->resolved_yaml);
    EXPECT_EQ(second->name, name);
    EXPECT_EQ(second->world.solids().size(), first->world.solids().size());
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lrodom::sim::test
