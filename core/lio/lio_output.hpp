#pragma once
// What the odometry reports per LiDAR scan, and at IMU rate between scans.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

#include "core/common/time.hpp"
#include "core/fusion/fusion_input.hpp"
#include "core/lio/voxel_map.hpp"

namespace lrodom::core {

// Bits of LioOutput::status: what went wrong or was noteworthy this scan (0: a clean update).
enum LioStatus : std::uint32_t {
  kLioInitializing = 1u << 0,        // no state yet: waiting for a still window (or the radar)
  kLioImuGap = 1u << 1,              // a gap between IMU samples beyond max_imu_gap_s
  kLioTimeJump = 1u << 2,            // an IMU sample or scan older than the filter's time, dropped
  kLioFewPoints = 1u << 3,           // fewer effective points than min_effective_points: no update
  kLioUpdateRejected = 1u << 4,      // the update diverged or stepped too far: undone
  kLioDegenerate = 1u << 5,          // the points leave some direction of the pose undetermined
  kLioReinitialized = 1u << 6,       // the state went non-finite and was started again
  kLioVelocityRejected = 1u << 7,    // a radar velocity failed the chi-square gate
  kLioMapRefused = 1u << 8,          // the map was full and refused new voxels
  kLioNoImu = 1u << 9,               // no IMU sample since the last scan
  kLioBadImu = 1u << 10,             // an IMU sample with a non-finite value, dropped
  kLioVelocityRecovered = 1u << 11,  // no radar target supported the state's velocity: reset
};

struct LioOutput {
  TimeNs time_ns = 0;                                  // the scan's end
  bool valid = false;                                  // a pose is available (initialised)
  std::uint64_t sequence = 0;                          // the scan's
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // body in the world
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  // Position (world) then rotation (small body-frame angles, R Exp(dtheta)), m^2 and rad^2. A
  // ROS publisher rotates the rotation block into the world frame (R C R^T).
  Eigen::Matrix<double, 6, 6> pose_covariance = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Vector3d body_velocity = Eigen::Vector3d::Zero();      // body frame, m/s
  Eigen::Vector3d body_angular_rate = Eigen::Vector3d::Zero();  // body frame, rad/s, bias off
  // Linear then angular.
  Eigen::Matrix<double, 6, 6> twist_covariance = Eigen::Matrix<double, 6, 6>::Zero();
  FusionMode mode = FusionMode::kLidar;
  std::uint32_t lidar_points = 0;  // after deskew and the range gate
  std::uint32_t downsampled_points = 0;
  std::uint32_t effective_points = 0;  // LiDAR points with an accepted plane, last iteration
  std::uint32_t effective_radar_points = 0;
  int iterations = 0;
  std::uint32_t velocity_updates = 0;     // radar velocities used since the last scan
  std::uint32_t status = 0;               // LioStatus bits
  double min_position_information = 0.0;  // smallest eigenvalue, 1/m^2
  // Directions of the pose (position and rotation) that the points left unconstrained this scan
  // (0..6): the IMU and the radar carried them.
  std::uint32_t degenerate_directions = 0;
  // Localisability along the position block's eigenvectors, smallest information first.
  Eigen::Vector3d position_localizability = Eigen::Vector3d::Zero();
  std::size_t map_points = 0;
  MapInsertStats map_insert;
};

// The IMU-rate pose, for consumers that need more than the scan rate.
struct PropagatedPose {
  TimeNs time_ns = 0;
  bool valid = false;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // world
};

}  // namespace lrodom::core
