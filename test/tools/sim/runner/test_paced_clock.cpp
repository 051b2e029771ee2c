#include <gtest/gtest.h>

#include "tools/sim/runner/paced_clock.hpp"

namespace lrodom::sim {
namespace {

TEST(PacedClock, StartsAtTheFirstWholePeriodOfTheSensorClock) {
  // Sensor clock 3.1 ms behind true time at the reference: true 10.000 s reads 9.9969 s, so the
  // first 5 ms sample of the sensor's clock is at sensor 10.000 s = true 10.0031 s.
  const SensorClock clock{-3'100'000, 0.0, 10'000'000'000};
  PacedClock paced(clock, 5'000'000, 10'000'000'000);
  EXPECT_EQ(paced.sensor_time(), 10'000'000'000);
  EXPECT_EQ(paced.true_time(), 10'003'100'000);
  paced.advance();
  EXPECT_EQ(paced.sensor_time(), 10'005'000'000);
  EXPECT_EQ(paced.true_time(), 10'008'100'000);
}

TEST(PacedClock, AFastClockEmitsMoreOftenInTrueTime) {
  // +100 ppm: 10000 periods of 1 ms on the sensor clock take 10 s / 1.0001 of true time.
  const SensorClock clock{0, 100.0, 0};
  PacedClock paced(clock, 1'000'000, 0);
  const core::TimeNs first = paced.true_time();
  for (int i = 0; i < 10'000; ++i) paced.advance();
  EXPECT_NEAR(static_cast<double>(paced.true_time() - first), 10e9 / 1.0001, 1.0);
}

TEST(SensorClock, ToTrueInvertsToSensor) {
  const SensorClock clock{1'700'000, 12.0, 1'780'308'000'000'000'000};
  for (core::TimeNs dt : {0LL, 1LL, 999'999'937LL, 300'000'000'000LL}) {
    const core::TimeNs t = clock.reference_ns + dt;
    // 12 ppm of 300 s is 3.6 ms: to_sensor adds it and the offset, to_true takes both back.
    EXPECT_NEAR(static_cast<double>(clock.to_true(clock.to_sensor(t)) - t), 0.0, 1.0);
  }
  EXPECT_EQ(clock.to_sensor(clock.reference_ns + 300'000'000'000) - clock.reference_ns,
            300'000'000'000 + 1'700'000 + 3'600'000);
}

}  // namespace
}  // namespace lrodom::sim
