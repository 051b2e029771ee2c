#pragma once
// An Xsens MTi-630-like IMU riding on the body: specific force and angular rate in the body
// frame, with white noise, a random initial bias and a bias random walk.
//
// Default numbers:
// - noise densities from the MTi-600 series datasheet: gyro 0.007 deg/s/sqrt(Hz), accelerometer
//   60 ug/sqrt(Hz); the discrete white-noise sigma per sample is density * sqrt(rate).
// - bias random walk from the datasheet's in-run bias stability (gyro 8 deg/h, accelerometer
//   10 ug): the walk is sized to drift by that much in 100 s, i.e. stability / sqrt(100 s). That is
//   a common reading of an Allan-deviation floor for simulation, not a datasheet number.
// - initial bias: 0.05 deg/s (gyro) and 1 mg (accelerometer) 1-sigma per axis, assumed values for
//   a MEMS unit after its factory calibration; the datasheet gives no turn-on spread.

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "core/common/time.hpp"
#include "tools/sim/motion/angles.hpp"
#include "tools/sim/motion/trajectory.hpp"

namespace lrodom::sim {

inline constexpr double kStandardGravity = 9.81;  // m/s^2, the g the issue and the tests use

struct ImuNoiseConfig {
  double gyro_noise_density = 0.007 * kDegToRad;                    // rad/s/sqrt(Hz)
  double accel_noise_density = 60e-6 * kStandardGravity;            // m/s^2/sqrt(Hz)
  double gyro_bias_random_walk = 8.0 / 3600.0 * kDegToRad / 10.0;   // rad/s/sqrt(s)
  double accel_bias_random_walk = 10e-6 * kStandardGravity / 10.0;  // m/s^2/sqrt(s)
  double gyro_initial_bias_sigma = 0.05 * kDegToRad;                // rad/s
  double accel_initial_bias_sigma = 1e-3 * kStandardGravity;        // m/s^2
};

struct ImuConfig {
  double rate_hz = 200.0;  // the MTi-630 runs at 200 or 400 Hz on this vehicle
  bool noise = true;       // false: ideal measurements (no white noise, no bias)
  std::uint64_t seed = 1;
  double gravity = kStandardGravity;
  ImuNoiseConfig noise_config;
};

struct ImuMeasurement {
  TimeNs time_ns = 0;                                   // true sample time
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();       // rad/s, body
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();      // specific force, m/s^2, body
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();  // true bias in this sample
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  BodyState truth;
};

class ImuModel {
 public:
  // Throws std::invalid_argument for a rate that is not positive.
  explicit ImuModel(const ImuConfig& config);

  // One sample at truth.time_ns; call in time order. The biases walk over the time since the
  // previous call, so the random draws depend only on the seed and the sample times.
  ImuMeasurement measure(const BodyState& truth);

  TimeNs period_ns() const noexcept { return period_ns_; }

 private:
  Eigen::Vector3d gaussian(double sigma);

  ImuConfig config_;
  TimeNs period_ns_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  Eigen::Vector3d gyro_bias_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_ = Eigen::Vector3d::Zero();
  TimeNs last_ns_ = 0;
  bool started_ = false;
};

}  // namespace lrodom::sim
