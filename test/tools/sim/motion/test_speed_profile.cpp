#include <gtest/gtest.h>

#include <stdexcept>

#include "tools/sim/motion/speed_profile.hpp"

namespace lrodom::sim {
namespace {

// 200 m: 1 s standing, a 2 s ramp to 10 m/s (10 m), cruise to 50 m (4 s), a 2 s ramp down to
// 5 m/s (15 m, to 65 m at 9 s), cruise to 195 m (26 s), a 2 s stop (5 m): 37 s in all.
SpeedProfileConfig braking_once() {
  SpeedProfileConfig c;
  c.cruise_speed_mps = 10.0;
  c.ramp_duration_s = 2.0;
  c.start_standstill_s = 1.0;
  c.changes = {SpeedChange{50.0, 5.0, 2.0}};
  return c;
}

TEST(SpeedProfile, SpeedChangeRampsSmoothlyBetweenCruiseSpeeds) {
  const SpeedProfile profile(braking_once(), 200.0);
  EXPECT_NEAR(profile.duration(), 37.0, 1e-12);
  const ProgressState cruising = profile.at(5.0);
  EXPECT_NEAR(cruising.distance, 30.0, 1e-12);
  EXPECT_NEAR(cruising.speed, 10.0, 1e-12);
  EXPECT_EQ(cruising.acceleration, 0.0);
  EXPECT_NEAR(profile.at(7.0).distance, 50.0, 1e-12);
  // Mid-ramp: half-way in speed, peak deceleration 1.5 * 5 / 2, distance 50 + 10 * 1 - 5 * 2 *
  // (1/8) (1 - 1/4) by the smoothstep's integral.
  const ProgressState mid = profile.at(8.0);
  EXPECT_NEAR(mid.speed, 7.5, 1e-12);
  EXPECT_NEAR(mid.acceleration, -3.75, 1e-12);
  EXPECT_NEAR(mid.distance, 59.0625, 1e-12);
  // Acceleration continuous at both ends of the change.
  EXPECT_NEAR(profile.at(7.0 + 1e-6).acceleration, 0.0, 1e-4);
  EXPECT_NEAR(profile.at(9.0 - 1e-6).acceleration, 0.0, 1e-4);
  const ProgressState slow = profile.at(20.0);
  EXPECT_NEAR(slow.distance, 65.0 + 5.0 * 11.0, 1e-9);
  EXPECT_NEAR(slow.speed, 5.0, 1e-12);
  // The stop ramp from the last speed ends on the path's end.
  EXPECT_NEAR(profile.at(36.0).acceleration, -1.5 * 5.0 / 2.0, 1e-12);
  EXPECT_NEAR(profile.at(37.0).distance, 200.0, 1e-9);
  EXPECT_EQ(profile.at(37.0).speed, 0.0);
  EXPECT_NEAR(profile.at(100.0).distance, 200.0, 1e-9);
}

TEST(SpeedProfile, DistanceIsTheIntegralOfSpeed) {
  SpeedProfileConfig c = braking_once();
  c.changes.push_back(SpeedChange{120.0, 12.0, 4.0});
  const SpeedProfile profile(c, 400.0);
  double integrated = 0.0;
  const double dt = 1e-3;
  for (double t = 0.0; t < profile.duration(); t += dt) {
    integrated += 0.5 * (profile.at(t).speed + profile.at(t + dt).speed) * dt;
  }
  EXPECT_NEAR(integrated, 400.0, 1e-3);
}

TEST(SpeedProfile, RefusesOverlappingChangesAndShortPaths) {
  SpeedProfileConfig c = braking_once();
  c.changes.push_back(SpeedChange{60.0, 8.0, 2.0});  // the first change ramps until 65 m
  EXPECT_THROW(SpeedProfile(c, 200.0), std::invalid_argument);
  EXPECT_THROW(SpeedProfile(braking_once(), 69.0), std::invalid_argument);  // 65 + 5 m needed
  EXPECT_NO_THROW(SpeedProfile(braking_once(), 70.0));
  c = braking_once();
  c.changes[0].start_m = 5.0;  // inside the start ramp
  EXPECT_THROW(SpeedProfile(c, 200.0), std::invalid_argument);
  c = braking_once();
  c.changes[0].speed_mps = 0.0;
  EXPECT_THROW(SpeedProfile(c, 200.0), std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::sim
