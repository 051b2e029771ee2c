#include "core/fusion/body_motion.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace lrodom::core {

namespace {

Eigen::Vector3d gyro(const ImuSample& s) noexcept {
  return Eigen::Vector3d{s.gyro_radps[0], s.gyro_radps[1], s.gyro_radps[2]};
}

Eigen::Quaterniond exp_so3(const Eigen::Vector3d& phi) noexcept {
  const double angle = phi.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond{1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()}.normalized();
  return Eigen::Quaterniond{Eigen::AngleAxisd{angle, phi / angle}};
}

// SO(3)'s left Jacobian: the integral over [0, 1] of exp(s phi) ds. A body turning at a constant
// rate w for dt with a constant body-frame velocity v moves exp-integral * v * dt = J(w dt) v dt:
// the exact arc, where a mid-point rotation would be off by O(dt^3).
Eigen::Matrix3d left_jacobian(const Eigen::Vector3d& phi) noexcept {
  const double angle = phi.norm();
  Eigen::Matrix3d k;
  k << 0.0, -phi.z(), phi.y(), phi.z(), 0.0, -phi.x(), -phi.y(), phi.x(), 0.0;
  if (angle < 1e-6) return Eigen::Matrix3d::Identity() + 0.5 * k + (1.0 / 6.0) * k * k;
  const double a2 = angle * angle;
  return Eigen::Matrix3d::Identity() + (1.0 - std::cos(angle)) / a2 * k +
         (angle - std::sin(angle)) / (a2 * angle) * k * k;
}

}  // namespace

Eigen::Vector3d angular_rate_at(std::span<const ImuSample> imu, TimeNs t) noexcept {
  if (imu.empty()) return Eigen::Vector3d::Zero();
  if (t <= imu.front().time_ns) return gyro(imu.front());
  if (t >= imu.back().time_ns) return gyro(imu.back());
  // First sample after t; the one before it exists because t > front.
  const auto after = std::upper_bound(imu.begin(), imu.end(), t,
                                      [](TimeNs v, const ImuSample& s) { return v < s.time_ns; });
  const ImuSample& b = *after;
  const ImuSample& a = *(after - 1);
  const TimeNs span = b.time_ns - a.time_ns;
  if (span <= 0) return gyro(b);
  const double f = static_cast<double>(t - a.time_ns) / static_cast<double>(span);
  return (1.0 - f) * gyro(a) + f * gyro(b);
}

Eigen::Isometry3d body_motion_between(std::span<const ImuSample> imu, TimeNs from, TimeNs to,
                                      const Eigen::Vector3d& body_velocity) noexcept {
  if (from == to) return Eigen::Isometry3d::Identity();
  const TimeNs lo = std::min(from, to);
  const TimeNs hi = std::max(from, to);

  // Pose of the body at hi in the body frame at lo, integrated piece by piece between the
  // interval's ends and the sample times inside it.
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  const auto first_inside = std::upper_bound(
      imu.begin(), imu.end(), lo, [](TimeNs v, const ImuSample& s) { return v < s.time_ns; });
  TimeNs t0 = lo;
  Eigen::Vector3d w0 = angular_rate_at(imu, lo);
  auto it = first_inside;
  while (t0 < hi) {
    const TimeNs t1 = (it != imu.end() && it->time_ns < hi) ? it->time_ns : hi;
    const Eigen::Vector3d w1 =
        (it != imu.end() && it->time_ns < hi) ? gyro(*it) : angular_rate_at(imu, hi);
    if (t1 > t0) {
      const double dt = to_seconds(t1 - t0);
      // The rate is linear over the piece, so its mid-point value is the mean of its ends.
      const Eigen::Vector3d w_mid = 0.5 * (w0 + w1);
      p += q * (left_jacobian(w_mid * dt) * (body_velocity * dt));
      q = (q * exp_so3(w_mid * dt)).normalized();
    }
    t0 = t1;
    w0 = w1;
    if (it != imu.end() && it->time_ns < hi) ++it;
  }

  Eigen::Isometry3d lo_from_hi = Eigen::Isometry3d::Identity();
  lo_from_hi.linear() = q.toRotationMatrix();
  lo_from_hi.translation() = p;
  // p_lo = lo_from_hi * p_hi. From lo to hi the answer maps p_lo to p_hi: the inverse.
  return from < to ? lo_from_hi.inverse() : lo_from_hi;
}

Eigen::Vector3d body_velocity_from_radar(const Eigen::Vector3d& radar_velocity,
                                         const Eigen::Isometry3d& body_from_radar,
                                         const Eigen::Vector3d& body_angular_rate) noexcept {
  return body_from_radar.linear() * radar_velocity -
         body_angular_rate.cross(body_from_radar.translation());
}

}  // namespace lrodom::core
