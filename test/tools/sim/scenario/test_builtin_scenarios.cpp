// The built-in scenarios against what they promise (config/scenarios/README.md), checked with
// geometry of the test's own rather than the world's ray casting.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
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

TEST(BuiltinScenarios, AreTheSeven) {
  EXPECT_EQ(builtin_scenario_names(),
            (std::vector<std::string>{"carpark", "carpark-deleted", "carpark-long", "garden",
                                      "garden-deleted", "smoke", "smoke-partial"}));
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
