#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenario_files.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::sim::test {
namespace {

using ::testing::HasSubstr;
using Walls = ScenarioFiles;

// Distance from `from` along `direction` to the first solid, or -1 when nothing is hit.
float hit_distance(const Scenario& s, const Eigen::Vector3f& from, const Eigen::Vector3f& dir) {
  const auto hit = s.world.cast(Ray{from, dir.normalized()}, 200.0f);
  return hit ? hit->distance : -1.0f;
}

// A straight corridor along x with walls 5 m either side of its centre line, 0.3 m thick and
// 4 m high, a ceiling slab at 4 m, and one cabinet every 50 m on the left wall.
const std::string kCorridor =
    kMinimal +
    "world:\n  walls:\n"
    "    - {points: &axis [[0, 0], [100, 0]], offset_m: 5, height: 4, thickness: 0.3,\n"
    "       fixtures: [{every_m: 50, first_m: 10, size: [1, 0.4, 2], across_m: -0.35}]}\n"
    "    - {points: *axis, offset_m: -5, height: 4, thickness: 0.3}\n"
    "    - {points: *axis, height: 0.5, thickness: 10.3, bottom_m: 4}\n";

TEST_F(Walls, CorridorWallsStandWhereTheirOffsetPutsThem) {
  const auto s = load_scenario(write("c.yaml", kCorridor));
  const Eigen::Vector3f inside(30.0f, 0.0f, 1.0f);
  // The walls' inner faces: 5 m - 0.15 m out; the ceiling's underside 3 m above.
  EXPECT_NEAR(hit_distance(*s, inside, {0, 1, 0}), 4.85f, 1e-4f);
  EXPECT_NEAR(hit_distance(*s, inside, {0, -1, 0}), 4.85f, 1e-4f);
  EXPECT_NEAR(hit_distance(*s, inside, {0, 0, 1}), 3.0f, 1e-4f);
  // The wall ends at x = 100: past it, nothing.
  EXPECT_EQ(hit_distance(*s, Eigen::Vector3f(101.0f, 0.0f, 1.0f), {0, 1, 0}), -1.0f);
  // Cabinets at 10 m and 60 m along the left wall, 0.4 m deep: their faces 4.45 m out.
  EXPECT_NEAR(hit_distance(*s, Eigen::Vector3f(10.0f, 0.0f, 1.0f), {0, 1, 0}), 4.45f, 1e-4f);
  EXPECT_NEAR(hit_distance(*s, Eigen::Vector3f(60.0f, 0.0f, 1.0f), {0, 1, 0}), 4.45f, 1e-4f);
  EXPECT_NEAR(hit_distance(*s, Eigen::Vector3f(35.0f, 0.0f, 1.0f), {0, 1, 0}), 4.85f, 1e-4f);
  // Looking along the corridor from inside, the cabinet at 60 m blocks a ray 4.6 m out:
  // its near face is at x = 59.5.
  EXPECT_NEAR(hit_distance(*s, Eigen::Vector3f(30.0f, 4.6f, 1.0f), {1, 0, 0}), 29.5f, 1e-3f);
}

TEST_F(Walls, CurvedWallKeepsItsOffsetRoundTheBendWithoutGaps) {
  // A 90 degree left bend with a 40 m radius: the outer wall 5 m right of the centre line has a
  // radius of 45 m about the arc's centre (60, 40).
  const auto s = load_scenario(write(
      "b.yaml", kMinimal + "world:\n  walls:\n"
                           "    - {points: [[0, 0], [100, 0], [100, 100]], corner_radius_m: 40,\n"
                           "       segment_m: 2, offset_m: -5, height: 4, thickness: 0.3}\n"));
  const Eigen::Vector3f centre(60.0f, 40.0f, 1.0f);
  for (int k = 0; k <= 36; ++k) {
    const float a = static_cast<float>(-std::numbers::pi / 2.0 + k * std::numbers::pi / 72.0);
    const float d = hit_distance(*s, centre, {std::cos(a), std::sin(a), 0.0f});
    // The inner face, 44.85 m out, to within the chords' sagitta (40 m (1 - cos(phi / 2)), 1.3 cm
    // for 2 m chords).
    EXPECT_NEAR(d, 44.85f, 0.02f) << "at " << a;
  }
}

TEST_F(Walls, BadWallsAreErrorsNamingTheKey) {
  EXPECT_THAT(load_error(write("a.yaml", kMinimal + "world:\n  walls:\n"
                                                    "    - {points: [[0, 0]], height: 3}\n")),
              HasSubstr("world.walls[0].points: has 1 points (at least 2)"));
  EXPECT_THAT(load_error(write("b.yaml", kMinimal + "world:\n  walls:\n"
                                                    "    - {points: [[0, 0], [5, 0]]}\n")),
              HasSubstr("world.walls[0].height"));
  EXPECT_THAT(
      load_error(write("c.yaml", kMinimal + "world:\n  walls:\n"
                                            "    - {points: [[0, 0], [0, 0]], height: 3}\n")),
      HasSubstr("repeats point 1"));
  EXPECT_THAT(load_error(write("d.yaml", kMinimal + "world:\n  walls:\n"
                                                    "    - {points: [[0, 0], [5, 0]], height: 3,\n"
                                                    "       fixtures: [{size: [1, 1, 1]}]}\n")),
              HasSubstr("world.walls[0].fixtures[0].every_m"));
}

TEST_F(Walls, SpeedChangesComeFromTheTrajectorysSpeedSection) {
  const auto s =
      load_scenario(write("s.yaml",
                          "trajectory:\n  waypoints: [[0, 0], [200, 0]]\n"
                          "  speed: {cruise_mps: 10, ramp_s: 2, start_standstill_s: 1,\n"
                          "          end_standstill_s: 0, changes: [{at_m: 50, speed_mps: 5}]}\n"));
  // As in SpeedProfile's own test: 37 s, 5 m/s after the change (its ramp_s the profile's 2 s).
  EXPECT_EQ(s->trajectory.end_ns() - s->trajectory.start_ns(), 37'000'000'000);
  const BodyState slow = s->trajectory.state(s->trajectory.start_ns() + 20'000'000'000);
  EXPECT_NEAR(slow.velocity.norm(), 5.0, 1e-9);
  EXPECT_THAT(load_error(write("t.yaml",
                               "trajectory:\n  waypoints: [[0, 0], [200, 0]]\n"
                               "  speed: {changes: [{at_m: 50, speed_mps: 90}]}\n")),
              HasSubstr("trajectory.speed.changes[0].speed_mps"));
}

}  // namespace
}  // namespace lrodom::sim::test
