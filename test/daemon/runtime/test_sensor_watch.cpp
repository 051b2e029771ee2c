// SensorWatch: silence is three of a sensor's periods without a delivery (at least 0.5 s), told
// once, and the return told once; an ended stream is never silent. The times are the test's.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "daemon/runtime/sensor_watch.hpp"

namespace lrodom::daemon {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

TEST(SensorWatch, SilenceLimitsAreThreePeriodsAndAtLeastHalfASecond) {
  SensorsConfig sensors;
  sensors.lidar.rpm = 600;          // 10 Hz: 0.3 s, raised to 0.5 s
  sensors.radar.cycle_rate_hz = 4;  // 0.75 s
  sensors.imu.rate_hz = 200;        // 15 ms, raised to 0.5 s
  const SensorWatch watch(sensors, Clock::now());
  EXPECT_EQ(watch.silence_limit(Sensor::kLidar), milliseconds(500));
  EXPECT_EQ(watch.silence_limit(Sensor::kRadar), milliseconds(750));
  EXPECT_EQ(watch.silence_limit(Sensor::kImu), milliseconds(500));
}

TEST(SensorWatch, QuietSensorIsSilentOnceAndBackOnce) {
  const Clock::time_point t0 = Clock::now();
  SensorWatch watch(SensorsConfig{}, t0);
  SensorCounts counts;
  counts.delivered = {100, 5, 200};
  EXPECT_TRUE(watch.check(counts, t0 + milliseconds(200)).empty());  // all moved
  counts.delivered = {100, 6, 300};                                  // the LiDAR stops
  EXPECT_TRUE(watch.check(counts, t0 + milliseconds(600)).empty());  // 0.4 s: not yet
  counts.delivered = {100, 7, 400};
  auto changes = watch.check(counts, t0 + milliseconds(700));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].sensor, Sensor::kLidar);
  EXPECT_TRUE(changes[0].silent);
  EXPECT_EQ(changes[0].quiet_for, milliseconds(500));
  EXPECT_TRUE(watch.silent(Sensor::kLidar));
  EXPECT_EQ(describe(changes[0]),
            "lidar: nothing for 0.5 s: no scans, so no poses until it is back");
  counts.delivered = {100, 8, 500};
  EXPECT_TRUE(watch.check(counts, t0 + milliseconds(900)).empty());  // told once

  counts.delivered = {101, 9, 600};
  changes = watch.check(counts, t0 + milliseconds(1100));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].silent);
  EXPECT_FALSE(changes[0].ended);
  EXPECT_EQ(changes[0].quiet_for, milliseconds(900));
  EXPECT_EQ(describe(changes[0]), "lidar: delivering again after 0.9 s of silence");
  EXPECT_FALSE(watch.silent(Sensor::kLidar));
}

TEST(SensorWatch, SilentFromTheStartAndEndedStreams) {
  const Clock::time_point t0 = Clock::now();
  SensorWatch watch(SensorsConfig{}, t0);
  SensorCounts counts;                 // nothing ever came
  counts.ended = {false, true, true};  // the CAN log of a paced replay has ended
  const auto changes = watch.check(counts, t0 + milliseconds(2000));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].sensor, Sensor::kLidar);
  EXPECT_FALSE(watch.silent(Sensor::kRadar));
  EXPECT_FALSE(watch.silent(Sensor::kImu));
}

TEST(SensorWatch, SilentStreamThatEndsIsNotSaidToBeBack) {
  const Clock::time_point t0 = Clock::now();
  SensorWatch watch(SensorsConfig{}, t0);
  SensorCounts counts;
  ASSERT_EQ(watch.check(counts, t0 + milliseconds(1000)).size(), 3u);  // all silent
  counts.ended = {true, false, false};  // the LiDAR's capture has ended
  const auto changes = watch.check(counts, t0 + milliseconds(1200));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].silent);
  EXPECT_TRUE(changes[0].ended);
  EXPECT_EQ(describe(changes[0]), "lidar: its stream has ended after 1.2 s of silence");
}

TEST(SensorWatch, EachSensorSaysWhatItsSilenceCosts) {
  EXPECT_EQ(describe({Sensor::kRadar, true, false, milliseconds(1500)}),
            "radar: nothing for 1.5 s: the odometry runs on the LiDAR and the IMU alone (no radar "
            "points, no Doppler)");
  EXPECT_EQ(describe({Sensor::kImu, true, false, milliseconds(500)}),
            "imu: nothing for 0.5 s: the odometry has no motion between scans: its poses are not "
            "to be trusted");
}

}  // namespace
}  // namespace lrodom::daemon
