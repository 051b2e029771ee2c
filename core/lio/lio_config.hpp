#pragma once
// Configuration of the LiDAR-inertial odometry, with documented defaults.

#include <cstddef>
#include <cstdint>

#include "core/lio/imu_initializer.hpp"
#include "core/lio/imu_propagation.hpp"
#include "core/lio/localizability.hpp"
#include "core/lio/voxel_downsample.hpp"
#include "core/lio/voxel_map.hpp"

namespace lrodom::core {

struct LioConfig {
  ImuNoise imu_noise;
  ImuInitializerConfig init;
  VoxelDownsampleConfig downsample;  // 0.5 m, FAST-LIO2's outdoor surface filter
  VoxelMapConfig map;

  // Iterated update: FAST-LIO2's 4 iterations, stopping when the step is below 1e-3.
  int max_iterations = 4;
  double convergence = 1e-3;
  // Converged on planes searched where the state has since moved by less than this: no second
  // search (a tenth of the 0.5 m map spacing; 5 mrad moves a point at 10 m by 5 cm).
  double research_distance_m = 0.05;
  double research_angle_rad = 0.005;
  // Point-to-plane: 5 neighbours, the farthest within sqrt(5) m, every neighbour within 0.1 m of
  // the fitted plane; FAST-LIO2's weight s = 1 - 0.9 |r| / sqrt(|p_body|) must exceed 0.9.
  std::size_t plane_neighbours = 5;
  double max_neighbour_distance_m = 2.2360679775;
  double plane_tolerance_m = 0.1;
  double min_point_weight = 0.9;
  double lidar_noise_var_m2 = 0.001;  // FAST-LIO2's LASER_POINT_COV
  double min_range_m = 1.0;           // nearer LiDAR points are the vehicle or noise
  // Fewer effective points: no LiDAR update this scan (propagation alone).
  std::size_t min_effective_points = 30;

  // Radar static points as measurements (selector modes radar and hybrid), with their own
  // covariance; a wider neighbour gate and plane tolerance, as their range and angles are
  // coarser than a LiDAR point's, and a chi-square gate on the residual.
  bool use_radar_points = true;
  double radar_max_neighbour_distance_m = 3.0;
  double radar_plane_tolerance_m = 0.2;
  double radar_residual_gate_sq = 6.63;  // chi-square, 1 degree of freedom, 0.99

  // The radar ego-velocity as a velocity measurement, with its fit covariance plus a floor
  // (the fit's covariance is near zero on clean data) and a chi-square gate.
  bool use_radar_velocity = true;
  double radar_velocity_floor_mps = 0.03;
  double radar_velocity_gate_sq = 11.34;  // chi-square, 3 degrees of freedom, 0.99
  // The way back. A radar velocity fails the gate either because the cycle is wrong (a large
  // moving object, such as an oncoming truck, fills the target list and RANSAC locks onto it)
  // or because the state's velocity is wrong and overconfident. In the first case some of the
  // cycle's targets still agree with the state's predicted velocity (the static world the
  // object did not hide); in the second none do. When no more than radar_min_state_support
  // targets agree (within radar_state_support_mps) for radar_velocity_recovery_s, the state's
  // velocity covariance is widened to cover the residual and the radar velocity applied.
  double radar_velocity_recovery_s = 0.5;
  double radar_state_support_mps = 0.15;  // the ego-velocity estimator's inlier threshold
  std::size_t radar_min_state_support = 3;

  // Robustness.
  double max_imu_gap_s = 0.05;  // a longer gap between samples is reported
  // A sample beyond these on any axis is garbage, not motion (an MTi saturates at 2000 deg/s and
  // 10 g, far below): dropped and reported (kLioBadImu) before it can blow the state up.
  double max_imu_rate_radps = 100.0;
  double max_imu_accel_mps2 = 1000.0;
  // A larger correction of position or rotation in one iteration is a divergence: rejected.
  double max_position_step_m = 1.0;
  double max_rotation_step_rad = 0.2;
  // Degenerate geometry (localizability.hpp): directions of the pose that the points do not
  // determine are reported, and with degeneracy_aware removed from the points' information, so
  // that the IMU and the radar's velocity carry them instead of spurious LiDAR constraints.
  LocalizabilityConfig localizability;
  bool degeneracy_aware = true;

  // Initial uncertainties (standard deviations).
  double init_accel_bias_sigma = 0.02;      // m/s^2, about 2 mg
  double init_gyro_bias_sigma = 0.002;      // rad/s, after the still window's mean
  double init_velocity_sigma = 0.05;        // m/s (moving start: the radar's)
  double init_still_velocity_sigma = 0.01;  // m/s (still start)
  double init_tilt_sigma = 0.01;            // rad
  double init_gravity_sigma = 0.01;         // m/s^2

  std::size_t max_scan_points = 60000;  // deskew buffer; a VLP-16 turn is about 29,000
  std::size_t max_radar_points = 256;
  std::size_t pose_history = 1024;  // IMU-rate poses kept for deskew (5 s at 200 Hz)
};

}  // namespace lrodom::core
