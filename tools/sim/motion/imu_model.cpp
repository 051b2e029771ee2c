#include "tools/sim/motion/imu_model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lrodom::sim {

ImuModel::ImuModel(const ImuConfig& config) : config_(config), rng_(config.seed) {
  if (!(config.rate_hz > 0.0)) {
    throw std::invalid_argument("imu.rate: " + std::to_string(config.rate_hz) +
                                " is not a rate (> 0 Hz)");
  }
  period_ns_ = std::llround(1e9 / config.rate_hz);
  if (config_.noise) {
    gyro_bias_ = gaussian(config_.noise_config.gyro_initial_bias_sigma);
    accel_bias_ = gaussian(config_.noise_config.accel_initial_bias_sigma);
  }
}

Eigen::Vector3d ImuModel::gaussian(double sigma) {
  // One draw per statement: the order of evaluation of constructor arguments is unspecified,
  // and the same seed must give the same samples with any compiler.
  const double a = normal_(rng_);
  const double b = normal_(rng_);
  const double c = normal_(rng_);
  return sigma * Eigen::Vector3d(a, b, c);
}

ImuMeasurement ImuModel::measure(const BodyState& truth) {
  const ImuNoiseConfig& nc = config_.noise_config;
  if (config_.noise && started_ && truth.time_ns > last_ns_) {
    const double sqrt_dt = std::sqrt(core::to_seconds(truth.time_ns - last_ns_));
    gyro_bias_ += gaussian(nc.gyro_bias_random_walk * sqrt_dt);
    accel_bias_ += gaussian(nc.accel_bias_random_walk * sqrt_dt);
  }
  started_ = true;
  last_ns_ = truth.time_ns;

  const Eigen::Vector3d gravity(0.0, 0.0, -config_.gravity);
  ImuMeasurement m;
  m.time_ns = truth.time_ns;
  m.truth = truth;
  m.gyro = truth.angular_velocity;
  m.accel = truth.orientation.conjugate() * (truth.acceleration - gravity);
  if (config_.noise) {
    const double sqrt_rate = std::sqrt(config_.rate_hz);
    m.gyro += gyro_bias_ + gaussian(nc.gyro_noise_density * sqrt_rate);
    m.accel += accel_bias_ + gaussian(nc.accel_noise_density * sqrt_rate);
    m.gyro_bias = gyro_bias_;
    m.accel_bias = accel_bias_;
  }
  return m;
}

}  // namespace lrodom::sim
