#pragma once
// The filter's starting state from the first IMU samples (and the radar when the vehicle is
// already moving).
//
// Standing still (the usual start): over a window of init_window_s whose angular rate and
// specific-force norm vary less than the thresholds (and whose mean rate and radar speed are
// small, see below), the mean specific force is gravity's
// reaction, so it gives roll and pitch (yaw is free: the world frame takes the body's) and
// gravity's magnitude, and the mean rate is the gyro bias. The accelerometer bias cannot be told
// from a tilt at rest; it starts at zero with its prior covariance.
//
// Already moving: when no still window has come within moving_after_s, and the radar's
// ego-velocity is valid at both ends of the last window, the body's velocity from the radar
// gives the motion's part of the specific force, f = R^T (dv/dt - g) in the body frame:
// averaged over the window, -R^T g = mean(f) - (v_end - v_start) / T - mean(w) x mean(v),
// with v the body-frame velocity (dv_body/dt = R^T dv/dt - w x v_body). The gyro bias is taken
// as zero (it cannot be told from the motion's rate) with its prior covariance, and the
// starting velocity is the radar's.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "core/common/imu_sample.hpp"
#include "core/lio/lio_state.hpp"

namespace lrodom::core {

struct ImuInitializerConfig {
  double init_window_s = 1.0;
  // Still: every sample's rate within this of the window's mean rate, and its specific-force
  // norm within accel_still_mps2 of the mean norm. The simulator's IMU at rest varies by about
  // 0.002 rad/s and 0.005 m/s^2 (2 sigma); a walking-pace vehicle by far more.
  double gyro_still_radps = 0.02;
  double accel_still_mps2 = 0.1;
  // A steady turn or a steady push varies no more than standing still does, so still also needs
  // a mean rate below a gyro bias's size (a MEMS gyro's is under 1 deg/s) and, where the radar
  // has measured in the window, a speed below a walking vehicle's creep.
  double max_still_rate_radps = 0.02;
  double max_still_speed_mps = 0.05;
  double moving_after_s = 2.0;
};

// What the initializer found.
struct InitialState {
  NavState state;
  bool moving = false;  // initialised from the radar, not from a still window
};

// The body's velocity in the body frame at a time, from the radar (body_velocity_from_radar).
struct BodyVelocitySample {
  std::int64_t time_ns = 0;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

// samples: the IMU samples so far, in time order. velocities: the radar's body velocities so
// far, in time order (empty if none). Returns the state at the last sample's time when a still
// window ends there, or when the moving rule applies; nothing otherwise.
std::optional<InitialState> initialize_from_imu(std::span<const ImuSample> samples,
                                                std::span<const BodyVelocitySample> velocities,
                                                const ImuInitializerConfig& config);

}  // namespace lrodom::core
