// The odometry filter on hand-built inputs: initialisation from a still IMU, registration of a
// known displacement in a box room, the degenerate case of a bare floor, the radar velocity's
// gate, and bad inputs (gaps, samples out of order, non-finite values) never giving a NaN pose.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "core/lio/lio_filter.hpp"

namespace {

using namespace lrodom::core;

constexpr TimeNs kStep = 5'000'000;  // 200 Hz

ImuSample still_sample(TimeNs t) {
  ImuSample s;
  s.time_ns = t;
  s.accel_mps2 = {0.0, 0.0, 9.81};
  return s;
}

// A 20 m x 20 m room seen from its middle, 1 m above its floor: floor and four walls 3 m high,
// points every 0.25 m, shifted by -offset (the sensor moved by +offset). Every point fired at
// the scan's start (no motion to deskew).
void room_scan(FusionInput& in, const Eigen::Vector3f& offset, bool floor_only, TimeNs start,
               TimeNs end) {
  in.clear();
  in.start_ns = start;
  in.end_ns = end;
  in.mode = FusionMode::kLidar;
  FusionPoint fp;
  fp.source = PointSource::kLidar;
  fp.covariance.setZero();
  fp.intensity = 10.0f;
  fp.time_offset_ns = 0;
  const auto add = [&](float x, float y, float z) {
    fp.position = Eigen::Vector3f{x, y, z} - offset;
    in.push(fp);
  };
  for (int i = -36; i <= 36; ++i) {
    for (int j = -36; j <= 36; ++j) {
      add(0.25f * static_cast<float>(i), 0.25f * static_cast<float>(j), -1.0f);
    }
  }
  if (floor_only) return;
  for (int i = -40; i <= 40; ++i) {
    for (int k = 0; k <= 12; ++k) {
      const float u = 0.25f * static_cast<float>(i);
      const float z = -1.0f + 0.25f * static_cast<float>(k);
      add(10.0f, u, z);
      add(-10.0f, u, z);
      add(u, 10.0f, z);
      add(u, -10.0f, z);
    }
  }
}

struct Rig {
  explicit Rig(const LioConfig& config = {})
      : filter(config, Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()) {}
  LioFilter filter;
  FusionInput input{40000, 1};
  TimeNs t = 0;
  void imu_until(TimeNs end) {
    for (; t <= end; t += kStep) filter.add_imu(still_sample(t));
  }
};

TEST(LioFilter, InitialisesFromAStillSecondAndReportsBeforeThat) {
  Rig rig;
  rig.imu_until(500'000'000);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 400'000'000, 500'000'000);
  const LioOutput& early = rig.filter.process_scan(rig.input);
  EXPECT_FALSE(early.valid);
  EXPECT_TRUE(early.status & kLioInitializing);
  rig.imu_until(1'100'000'000);
  ASSERT_TRUE(rig.filter.initialized());
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 1'000'000'000, 1'100'000'000);
  const LioOutput& first = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(first.valid);
  EXPECT_EQ(first.status, 0u);
  EXPECT_GT(first.map_points, 1000u);
  EXPECT_LT(first.position.norm(), 1e-6);
}

TEST(LioFilter, RegistersAKnownDisplacement) {
  // The IMU says still and the room says the sensor moved 8 cm along x and 3 cm along y. With
  // the default still start (velocity sigma 0.01 m/s) the prior would rightly hold the position
  // back; here the start admits a creeping vehicle, so the room decides.
  LioConfig config;
  config.init_still_velocity_sigma = 1.0;
  Rig rig(config);
  rig.imu_until(1'100'000'000);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 1'000'000'000, 1'100'000'000);
  rig.filter.process_scan(rig.input);
  rig.imu_until(1'200'000'000);
  room_scan(rig.input, Eigen::Vector3f{0.08f, 0.03f, 0.0f}, false, 1'100'000'000, 1'200'000'000);
  const LioOutput& out = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(out.valid);
  EXPECT_NEAR(out.position.x(), 0.08, 0.005);
  EXPECT_NEAR(out.position.y(), 0.03, 0.005);
  EXPECT_NEAR(out.position.z(), 0.0, 0.005);
  EXPECT_GT(out.effective_points, 1000u);
  EXPECT_GE(out.iterations, 2);
  EXPECT_FALSE(out.status & kLioDegenerate);
}

TEST(LioFilter, ABareFloorIsDegenerate) {
  Rig rig;
  rig.imu_until(1'100'000'000);
  room_scan(rig.input, Eigen::Vector3f::Zero(), true, 1'000'000'000, 1'100'000'000);
  rig.filter.process_scan(rig.input);
  rig.imu_until(1'200'000'000);
  room_scan(rig.input, Eigen::Vector3f::Zero(), true, 1'100'000'000, 1'200'000'000);
  const LioOutput& out = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(out.valid);
  EXPECT_TRUE(out.status & kLioDegenerate);
  EXPECT_LT(out.min_position_information, 1.0);  // nothing along x and y
  EXPECT_LT(out.position.norm(), 0.01);
}

TEST(LioFilter, RadarVelocityIsUsedAndItsOutliersGated) {
  Rig rig;
  rig.imu_until(1'100'000'000);
  const double before = rig.filter.covariance()(kErrVelocity, kErrVelocity);
  EgoVelocity zero;
  zero.status = EgoVelocityStatus::kValid;
  zero.covariance = Eigen::Matrix3d::Identity() * 1e-4;
  rig.filter.add_radar_velocity(rig.t, zero, {});
  EXPECT_LT(rig.filter.covariance()(kErrVelocity, kErrVelocity), before);
  EgoVelocity fast = zero;
  fast.velocity = {5.0, 0.0, 0.0};
  rig.filter.add_radar_velocity(rig.t, fast, {});
  EXPECT_LT(rig.filter.state().velocity.norm(), 1e-3);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, rig.t - 100'000'000, rig.t);
  const LioOutput& out = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(out.status & kLioVelocityRejected);
  EXPECT_EQ(out.velocity_updates, 1u);
}

// Targets straight ahead of the radar with radial speed v_d: static ones say the radar moves
// at -v_d along x.
std::vector<RadarPoint> targets_ahead(float radial_speed, int count) {
  std::vector<RadarPoint> t(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const float y = 0.5f * static_cast<float>(i - count / 2);
    t[static_cast<std::size_t>(i)] = RadarPoint{
        20.0f, y,    0.0f, 20.0f, 0.0f, 0.0f, radial_speed * 20.0f / std::hypot(20.0f, y),
        0.0f,  20.0f};
  }
  return t;
}

// A confident radar velocity of `speed` straight ahead.
EgoVelocity forward_at(double speed) {
  EgoVelocity ego;
  ego.status = EgoVelocityStatus::kValid;
  ego.covariance = Eigen::Matrix3d::Identity() * 1e-4;
  ego.velocity = {speed, 0.0, 0.0};
  return ego;
}

TEST(LioFilter, ARadarVelocityOfThePastIsMatchedToTheStateThen) {
  // Still start, then 2 s at 1 m/s^2 straight ahead: 2 m/s now. A cycle measured 50 ms ago
  // (one that came after the scan that moved the filter on) saw 1.95 m/s, the truth then: it
  // agrees with the state, and leaves its velocity where it is. Taken as a measurement of now
  // it would pull it 5 cm/s back.
  Rig rig;
  rig.imu_until(1'100'000'000);
  ASSERT_TRUE(rig.filter.initialized());
  const TimeNs start = rig.t - kStep;  // the last still sample
  for (; rig.t <= start + 2'000'000'000; rig.t += kStep) {
    ImuSample s = still_sample(rig.t);
    s.accel_mps2 = {1.0, 0.0, 9.81};
    rig.filter.add_imu(s);
  }
  const TimeNs now = rig.t - kStep;
  ASSERT_EQ(rig.filter.time_ns(), now);
  const double speed = rig.filter.state().velocity.x();
  ASSERT_NEAR(speed, 2.0, 0.01);
  const double elapsed = 1e-9 * static_cast<double>(now - start);
  const TimeNs measured = now - 50'000'000;
  const double then = speed - 0.05;  // the IMU's own 1 m/s^2 over 50 ms
  const std::optional<VelocityPrior> prior = rig.filter.radar_velocity_prior(measured);
  ASSERT_TRUE(prior);
  EXPECT_NEAR(prior->velocity.x(), then, 1e-9);
  rig.filter.add_radar_velocity(measured, forward_at(then), {});
  EXPECT_NEAR(rig.filter.state().velocity.x(), speed, 1e-4);
  EXPECT_NEAR(rig.filter.state().velocity.x(), elapsed, 0.01);
  EXPECT_EQ(rig.filter.time_ns(), now) << "a measurement of the past moves no time on";
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, now - 100'000'000, now);
  EXPECT_EQ(rig.filter.process_scan(rig.input).velocity_updates, 1u);
}

TEST(LioFilter, ARadarVelocityOlderThanThePoseHistoryIsNotUsed) {
  LioConfig config;
  config.pose_history = 64;  // 0.32 s at 200 Hz
  Rig rig(config);
  rig.imu_until(2'000'000'000);
  ASSERT_TRUE(rig.filter.initialized());
  const ErrorCovariance before = rig.filter.covariance();
  EXPECT_FALSE(rig.filter.radar_velocity_prior(rig.t - 1'000'000'000));
  rig.filter.add_radar_velocity(rig.t - 1'000'000'000, forward_at(0.0), {});
  EXPECT_EQ(rig.filter.covariance(), before);
}

TEST(LioFilter, RejectedRadarVelocitiesHaveAWayBackWhenNoTargetSupportsTheState) {
  // Still start (velocity sigma 0.01 m/s), then every radar cycle says 5 m/s forward and no
  // target agrees with standing still: after radar_velocity_recovery_s the state gives way.
  Rig rig;
  rig.imu_until(1'100'000'000);
  const EgoVelocity fast = forward_at(5.0);
  const std::vector<RadarPoint> moving_world = targets_ahead(-5.0f, 20);
  for (int cycle = 0; cycle < 8; ++cycle) {  // 0.4 s: not yet
    rig.imu_until(rig.t + 50'000'000);
    rig.filter.add_radar_velocity(rig.t, fast, moving_world);
  }
  EXPECT_LT(rig.filter.state().velocity.norm(), 0.05);
  for (int cycle = 0; cycle < 4; ++cycle) {
    rig.imu_until(rig.t + 50'000'000);
    rig.filter.add_radar_velocity(rig.t, fast, moving_world);
  }
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, rig.t - 100'000'000, rig.t);
  const std::uint32_t status = rig.filter.process_scan(rig.input).status;
  EXPECT_TRUE(status & kLioVelocityRecovered);
  EXPECT_GT(rig.filter.covariance()(kErrVelocity, kErrVelocity), 0.0);
  // The radar's 5 m/s, less what the room (which says the vehicle has not moved) held back.
  EXPECT_GT(rig.filter.state().velocity.x(), 2.0);
}

TEST(LioFilter, AMovingObjectFillingTheRadarDoesNotOverrideTheState) {
  // The same wrong velocity for a whole second, but half the targets (the static world beside
  // the object) agree with standing still: the cycles are wrong, the state is kept.
  Rig rig;
  rig.imu_until(1'100'000'000);
  const EgoVelocity locked = forward_at(5.0);
  std::vector<RadarPoint> targets = targets_ahead(-5.0f, 20);
  const std::vector<RadarPoint> still_world = targets_ahead(0.0f, 10);
  targets.insert(targets.end(), still_world.begin(), still_world.end());
  for (int cycle = 0; cycle < 20; ++cycle) {
    rig.imu_until(rig.t + 50'000'000);
    rig.filter.add_radar_velocity(rig.t, locked, targets);
  }
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, rig.t - 100'000'000, rig.t);
  const LioOutput& out = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(out.status & kLioVelocityRejected);
  EXPECT_FALSE(out.status & kLioVelocityRecovered);
  EXPECT_LT(rig.filter.state().velocity.norm(), 0.05);
}

TEST(LioFilter, BadImuInputIsReportedAndNeverPoisonsThePose) {
  Rig rig;
  rig.imu_until(1'100'000'000);
  ImuSample nan = still_sample(rig.t);
  nan.gyro_radps[0] = std::numeric_limits<double>::quiet_NaN();
  rig.filter.add_imu(nan);
  rig.filter.add_imu(still_sample(rig.t - 20 * kStep));  // older than the last
  rig.t += 40 * kStep;                                   // a 0.2 s gap
  rig.imu_until(rig.t);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, rig.t - 100'000'000, rig.t - kStep);
  const LioOutput& out = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(out.valid);
  EXPECT_TRUE(out.status & kLioBadImu);
  EXPECT_TRUE(out.status & kLioTimeJump);
  EXPECT_TRUE(out.status & kLioImuGap);
  EXPECT_TRUE(out.position.allFinite());
  EXPECT_TRUE(rig.filter.state().finite());
  // A scan older than the filter's time is reported and not used.
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 0, 50'000'000);
  const LioOutput& old = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(old.status & kLioTimeJump);
  EXPECT_FALSE(old.valid);
}

TEST(LioFilter, AnImpossibleImuSampleIsDroppedNotIntegrated) {
  Rig rig;
  rig.imu_until(1'100'000'000);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 1'000'000'000, 1'100'000'000);
  ASSERT_TRUE(rig.filter.process_scan(rig.input).valid);
  ImuSample wild = still_sample(rig.t);
  wild.accel_mps2[0] = 1e200;  // finite, and no IMU measures it
  rig.filter.add_imu(wild);
  rig.t += kStep;
  rig.imu_until(1'200'000'000);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 1'100'000'000, 1'200'000'000);
  const LioOutput& out = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(out.valid);
  EXPECT_TRUE(out.status & kLioBadImu);
  EXPECT_FALSE(out.status & kLioReinitialized);
  EXPECT_LT(out.position.norm(), 1e-3);
}

// With the plausibility limits opened, the same sample drives the state past what a double
// holds: the filter restarts from the IMU in a new world frame, and until then hands out no pose
// at all, neither per scan nor at IMU rate.
TEST(LioFilter, ARestartInvalidatesEveryPoseUntilItHasInitialisedAgain) {
  LioConfig config;
  config.max_imu_accel_mps2 = 1e300;
  Rig rig(config);
  rig.imu_until(1'100'000'000);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 1'000'000'000, 1'100'000'000);
  ASSERT_TRUE(rig.filter.process_scan(rig.input).valid);
  ASSERT_TRUE(rig.filter.propagated().valid);
  ImuSample wild = still_sample(rig.t);
  wild.accel_mps2[0] = 1e200;
  rig.filter.add_imu(wild);
  rig.t += kStep;
  rig.filter.add_imu(still_sample(rig.t));  // the interval [wild, this] integrates 5e199 m/s^2
  rig.t += kStep;
  EXPECT_FALSE(rig.filter.initialized());
  EXPECT_FALSE(rig.filter.propagated().valid);

  rig.imu_until(1'300'000'000);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 1'200'000'000, 1'300'000'000);
  const LioOutput& restarted = rig.filter.process_scan(rig.input);
  EXPECT_FALSE(restarted.valid);
  EXPECT_TRUE(restarted.status & kLioReinitialized);
  EXPECT_TRUE(restarted.status & kLioInitializing);
  EXPECT_FALSE(rig.filter.propagated().valid);

  // A still second later it has started again, from an empty map, at the new frame's origin.
  rig.imu_until(2'500'000'000);
  ASSERT_TRUE(rig.filter.initialized());
  EXPECT_TRUE(rig.filter.propagated().valid);
  EXPECT_LT(rig.filter.propagated().position.norm(), 1e-6);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 2'400'000'000, 2'500'000'000);
  const LioOutput& again = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(again.valid);
  EXPECT_FALSE(again.status & kLioReinitialized);
  EXPECT_GT(again.map_points, 1000u);
  EXPECT_LT(again.position.norm(), 1e-3);
}

TEST(LioFilter, ScanWithoutPointsPropagatesOnTheImu) {
  Rig rig;
  rig.imu_until(1'100'000'000);
  room_scan(rig.input, Eigen::Vector3f::Zero(), false, 1'000'000'000, 1'100'000'000);
  rig.filter.process_scan(rig.input);
  rig.imu_until(1'200'000'000);
  rig.input.clear();
  rig.input.start_ns = 1'100'000'000;
  rig.input.end_ns = 1'200'000'000;
  rig.input.mode = FusionMode::kRadar;
  const LioOutput& out = rig.filter.process_scan(rig.input);
  EXPECT_TRUE(out.valid);
  EXPECT_TRUE(out.status & kLioFewPoints);
  EXPECT_EQ(out.mode, FusionMode::kRadar);
  EXPECT_LT(out.position.norm(), 1e-3);
}

}  // namespace
