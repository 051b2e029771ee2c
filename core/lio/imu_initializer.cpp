#include "core/lio/imu_initializer.hpp"

#include <algorithm>
#include <cmath>

#include "core/lio/imu_vectors.hpp"

namespace lrodom::core {
namespace {

// The rotation that levels the body: R maps the body-frame "up" (the specific force's
// direction at rest) onto the world's z, with no yaw about it.
Eigen::Matrix3d level_rotation(const Eigen::Vector3d& up_in_body) {
  return Eigen::Quaterniond::FromTwoVectors(up_in_body.normalized(), Eigen::Vector3d::UnitZ())
      .toRotationMatrix();
}

}  // namespace

std::optional<InitialState> initialize_from_imu(std::span<const ImuSample> samples,
                                                std::span<const BodyVelocitySample> velocities,
                                                const ImuInitializerConfig& config) {
  if (samples.size() < 2) return std::nullopt;
  const std::int64_t last = samples.back().time_ns;
  const auto window_ns = static_cast<std::int64_t>(config.init_window_s * 1e9);
  if (last - samples.front().time_ns < window_ns) return std::nullopt;
  std::size_t first = samples.size() - 1;
  while (first > 0 && last - samples[first - 1].time_ns <= window_ns) --first;
  const std::span<const ImuSample> window = samples.subspan(first);

  Eigen::Vector3d mean_gyro = Eigen::Vector3d::Zero();
  Eigen::Vector3d mean_accel = Eigen::Vector3d::Zero();
  double mean_norm = 0.0;
  for (const ImuSample& s : window) {
    mean_gyro += gyro_of(s);
    mean_accel += accel_of(s);
    mean_norm += accel_of(s).norm();
  }
  const auto n = static_cast<double>(window.size());
  mean_gyro /= n;
  mean_accel /= n;
  mean_norm /= n;
  bool still = true;
  for (const ImuSample& s : window) {
    if ((gyro_of(s) - mean_gyro).norm() > config.gyro_still_radps ||
        std::abs(accel_of(s).norm() - mean_norm) > config.accel_still_mps2) {
      still = false;
      break;
    }
  }
  if (mean_gyro.norm() > config.max_still_rate_radps) still = false;
  for (const BodyVelocitySample& v : velocities) {
    if (v.time_ns >= window.front().time_ns && v.velocity.norm() > config.max_still_speed_mps) {
      still = false;
    }
  }
  InitialState out;
  if (still && mean_accel.norm() > 1.0) {
    out.state.rotation = level_rotation(mean_accel);
    out.state.gyro_bias = mean_gyro;
    out.state.gravity = Eigen::Vector3d{0.0, 0.0, -mean_accel.norm()};
    return out;
  }

  const auto moving_ns = static_cast<std::int64_t>(config.moving_after_s * 1e9);
  if (last - samples.front().time_ns < moving_ns || velocities.size() < 2) return std::nullopt;
  // Radar velocities nearest the window's ends, and the window they span.
  const std::int64_t t0 = window.front().time_ns;
  const auto nearest = [&](std::int64_t t) {
    return *std::min_element(velocities.begin(), velocities.end(),
                             [t](const BodyVelocitySample& a, const BodyVelocitySample& b) {
                               return std::llabs(a.time_ns - t) < std::llabs(b.time_ns - t);
                             });
  };
  const BodyVelocitySample v0 = nearest(t0);
  const BodyVelocitySample v1 = nearest(last);
  // Both within a radar period or so of the window's ends, or they span another interval than
  // the mean specific force does.
  constexpr std::int64_t kMaxEndGapNs = 100'000'000;
  if (std::llabs(v0.time_ns - t0) > kMaxEndGapNs || std::llabs(v1.time_ns - last) > kMaxEndGapNs) {
    return std::nullopt;
  }
  const double span_s = 1e-9 * static_cast<double>(v1.time_ns - v0.time_ns);
  if (span_s < 0.5 * config.init_window_s) return std::nullopt;
  const Eigen::Vector3d mean_velocity = 0.5 * (v0.velocity + v1.velocity);
  const Eigen::Vector3d up =
      mean_accel - (v1.velocity - v0.velocity) / span_s - mean_gyro.cross(mean_velocity);
  if (!(up.norm() > 1.0)) return std::nullopt;
  out.state.rotation = level_rotation(up);
  out.state.gravity = Eigen::Vector3d{0.0, 0.0, -up.norm()};
  out.state.velocity = out.state.rotation * v1.velocity;
  out.moving = true;
  return out;
}

}  // namespace lrodom::core
