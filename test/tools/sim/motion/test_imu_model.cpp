#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test/tools/sim/motion/test_paths.hpp"
#include "tools/sim/motion/imu_model.hpp"

namespace lrodom::sim {
namespace {

constexpr TimeNs kSec = core::kNsPerSec;

ImuConfig ideal(double rate_hz = 200.0) {
  ImuConfig c;
  c.rate_hz = rate_hz;
  c.noise = false;
  return c;
}

std::vector<ImuMeasurement> record(const Trajectory& traj, ImuModel& imu) {
  std::vector<ImuMeasurement> out;
  for (TimeNs t = traj.start_ns(); t <= traj.end_ns(); t += imu.period_ns()) {
    out.push_back(imu.measure(traj.state(t)));
  }
  return out;
}

TEST(ImuModel, StraightCruiseSensesOnlyGravity) {
  const Trajectory traj(test::straight(0.0, 2.0));
  ImuModel imu(ideal());
  const ImuMeasurement m = imu.measure(traj.state(traj.start_ns() + 10 * kSec));
  EXPECT_NEAR((m.accel - Eigen::Vector3d(0.0, 0.0, 9.81)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.gyro.norm(), 0.0, 1e-12);
  // Mid-ramp (1 s standing + 1 s): forward acceleration 1.5 v / T = 1.5 m/s^2 adds to f_x.
  const ImuMeasurement ramp = imu.measure(traj.state(traj.start_ns() + 2 * kSec));
  EXPECT_NEAR((ramp.accel - Eigen::Vector3d(1.5, 0.0, 9.81)).norm(), 0.0, 1e-12);
}

TEST(ImuModel, SlopeTiltsGravityIntoForwardAxis) {
  const double alpha = std::atan(0.1);
  const Trajectory traj(test::straight(0.1, 1.0));
  ImuModel imu(ideal());
  const ImuMeasurement m = imu.measure(traj.state(traj.start_ns() + 10 * kSec));
  const Eigen::Vector3d expected(9.81 * std::sin(alpha), 0.0, 9.81 * std::cos(alpha));
  EXPECT_NEAR((m.accel - expected).norm(), 0.0, 1e-12);
}

TEST(ImuModel, CircleSensesYawRateAndCentripetalForce) {
  const double r = 10.0;
  const double v = 1.5;
  const Trajectory traj(test::circle(r, v));
  ImuModel imu(ideal());
  const ImuMeasurement m = imu.measure(traj.state(traj.start_ns() + 30 * kSec));
  EXPECT_NEAR(m.gyro.z(), v / r, 1e-3 * v / r);
  EXPECT_NEAR(m.accel.x(), 0.0, 1e-9);
  EXPECT_NEAR(m.accel.y(), v * v / r, 1e-3 * v * v / r);
  EXPECT_NEAR(m.accel.z(), 9.81, 1e-9);
}

struct StrapdownError {
  double position = 0.0;  // m, worst over the run
  double attitude = 0.0;  // rad
};

// Second-order strapdown from the true initial state: rotation by the trapezoidal rate with the
// two-sample coning term, then trapezoidal velocity and the matching position update.
StrapdownError integrate(const std::vector<ImuMeasurement>& samples) {
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  Eigen::Quaterniond q = samples.front().truth.orientation;
  Eigen::Vector3d v = samples.front().truth.velocity;
  Eigen::Vector3d p = samples.front().truth.position;
  Eigen::Vector3d a = q * samples.front().accel + g;
  StrapdownError err;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const ImuMeasurement& m0 = samples[k - 1];
    const ImuMeasurement& m1 = samples[k];
    const double dt = core::to_seconds(m1.time_ns - m0.time_ns);
    const Eigen::Vector3d theta =
        0.5 * (m0.gyro + m1.gyro) * dt + m0.gyro.cross(m1.gyro) * dt * dt / 12.0;
    if (theta.norm() > 0.0)
      q = q * Eigen::Quaterniond(Eigen::AngleAxisd(theta.norm(), theta.normalized()));
    q.normalize();
    const Eigen::Vector3d a1 = q * m1.accel + g;
    p += v * dt + (2.0 * a + a1) * dt * dt / 6.0;
    v += 0.5 * (a + a1) * dt;
    a = a1;
    err.position = std::max(err.position, (p - m1.truth.position).norm());
    err.attitude = std::max(err.attitude, q.angularDistance(m1.truth.orientation));
  }
  return err;
}

TEST(ImuModel, IntegratingIdealSamplesReproducesTheTrajectory) {
  const Trajectory traj(test::winding());
  ASSERT_GT(traj.end_ns() - traj.start_ns(), 55 * kSec);
  ImuModel imu200(ideal(200.0));
  ImuModel imu400(ideal(400.0));
  const StrapdownError e200 = integrate(record(traj, imu200));
  const StrapdownError e400 = integrate(record(traj, imu400));
  // A second-order scheme leaves a global error ~ T dt^2 times the motion's higher derivatives,
  // plus dt^2 terms where the jerk and the rate's derivative jump (spline knots, ramp ends).
  // This path gives 0.24 mm and 9e-8 rad at 200 Hz; 2 mm and 1e-6 rad keep a margin of ~10 and
  // are still far below any inconsistency between pose and derivatives: dropping the roll-rate
  // term alone gives 500 m and 0.1 rad.
  EXPECT_LT(e200.position, 2e-3);
  EXPECT_LT(e200.attitude, 1e-6);
  EXPECT_LT(e400.attitude, 1e-6);
  // The residual is discretisation error: it shrinks with the step, as a second-order one does
  // (4.6 times here for half the step).
  EXPECT_LT(e400.position, e200.position / 3.0);
}

// Sample standard deviation per axis of value(k) over n samples.
template <typename F>
Eigen::Vector3d sample_std(int n, F value) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d x = value(k);
    sum += x;
    sum_sq += x.cwiseProduct(x);
  }
  const Eigen::Vector3d mean = sum / n;
  return ((sum_sq / n - mean.cwiseProduct(mean)) * n / (n - 1.0)).cwiseSqrt();
}

TEST(ImuModel, StaticNoiseMatchesTheDensities) {
  for (double rate : {200.0, 400.0}) {
    ImuConfig config;
    config.rate_hz = rate;
    config.seed = 42;
    ImuModel imu(config);
    BodyState still;  // at rest, level: measures (0, 0, g) plus errors
    std::vector<ImuMeasurement> samples;
    const int n = 100'000;
    for (int k = 0; k < n; ++k) {
      still.time_ns = k * imu.period_ns();
      samples.push_back(imu.measure(still));
    }
    // 1e5 samples estimate a sigma to 1 / sqrt(2 n) ~ 0.2 %; the bias walk adds ~0.2 % of
    // variance over these minutes. 2 % is many sigma wide and still catches a wrong scaling.
    const double gyro_sigma = 0.007 * kDegToRad * std::sqrt(rate);
    const double accel_sigma = 60e-6 * 9.81 * std::sqrt(rate);
    const Eigen::Vector3d gyro_std =
        sample_std(n, [&](int k) -> Eigen::Vector3d { return samples[k].gyro; });
    const Eigen::Vector3d accel_std =
        sample_std(n, [&](int k) -> Eigen::Vector3d { return samples[k].accel; });
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(gyro_std[i], gyro_sigma, 0.02 * gyro_sigma) << rate << " Hz axis " << i;
      EXPECT_NEAR(accel_std[i], accel_sigma, 0.02 * accel_sigma) << rate << " Hz axis " << i;
    }
    // The bias random walk: increments of the true bias have sigma rw sqrt(dt).
    const double dt = core::to_seconds(imu.period_ns());
    const double gyro_rw = config.noise_config.gyro_bias_random_walk * std::sqrt(dt);
    const Eigen::Vector3d walk_std = sample_std(n - 1, [&](int k) -> Eigen::Vector3d {
      return samples[k + 1].gyro_bias - samples[k].gyro_bias;
    });
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(walk_std[i], gyro_rw, 0.02 * gyro_rw);
  }
}

TEST(ImuModel, SameSeedRepeatsAndOtherSeedsDiffer) {
  const Trajectory traj(test::straight(0.0, 2.0));
  ImuConfig config;
  config.seed = 7;
  ImuModel a(config);
  ImuModel b(config);
  config.seed = 8;
  ImuModel c(config);
  const std::vector<ImuMeasurement> ra = record(traj, a);
  const std::vector<ImuMeasurement> rb = record(traj, b);
  const std::vector<ImuMeasurement> rc = record(traj, c);
  ASSERT_EQ(ra.size(), rb.size());
  int differing = 0;
  for (std::size_t k = 0; k < ra.size(); ++k) {
    EXPECT_EQ(ra[k].gyro, rb[k].gyro);
    EXPECT_EQ(ra[k].accel, rb[k].accel);
    if (ra[k].gyro != rc[k].gyro && ra[k].accel != rc[k].accel) ++differing;
  }
  EXPECT_EQ(differing, static_cast<int>(ra.size()));
}

TEST(ImuModel, NoiseOffIsExactTruthAndRateSetsThePeriod) {
  ImuModel imu(ideal(400.0));
  EXPECT_EQ(imu.period_ns(), 2'500'000);
  const Trajectory traj(test::winding());
  const BodyState s = traj.state(traj.start_ns() + 20 * kSec);
  const ImuMeasurement m = imu.measure(s);
  EXPECT_EQ(m.time_ns, s.time_ns);
  EXPECT_EQ(m.gyro, s.angular_velocity);
  EXPECT_EQ(m.gyro_bias, Eigen::Vector3d::Zero());
  EXPECT_NEAR((s.orientation * m.accel - s.acceleration - Eigen::Vector3d(0, 0, 9.81)).norm(), 0.0,
              1e-12);
  EXPECT_THROW(ImuModel{ideal(0.0)}, std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::sim
