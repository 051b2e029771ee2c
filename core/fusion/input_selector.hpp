#pragma once
// The input selector: per LiDAR scan, decides from the radar whether the LiDAR can be trusted
// (degeneracy detection), removes LiDAR points on moving objects, and assembles the points the
// odometry uses, in the LiDAR frame (the paper's Algorithm 1, plus the sector mode).
//
// When the radar's ego-velocity is not valid there is no static/dynamic split this scan, so
// nothing can be matched: every decision in force is held (scan and sectors), only the earlier
// cycles' moving targets remove points, and no radar point is used (none is known to be
// static). The mode
// follows the held decision: LiDAR usable gives kLidar (in sector mode, kHybrid with the held
// degraded sectors' LiDAR points still dropped, as the smoke is assumed still there); LiDAR not
// usable gives kRadar with no points, and the odometry then propagates on the IMU alone.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>

#include "core/common/lidar_scan.hpp"
#include "core/common/radar_scan.hpp"
#include "core/fusion/degeneracy_detector.hpp"
#include "core/fusion/dynamic_point_filter.hpp"
#include "core/fusion/fusion_input.hpp"
#include "core/fusion/moving_target_confirmation.hpp"
#include "core/fusion/point_grid.hpp"
#include "core/fusion/radar_sectors.hpp"
#include "core/fusion/range_image.hpp"
#include "core/fusion/selector_config.hpp"
#include "core/radar/ego_velocity.hpp"

namespace lrodom::core {

// A radar cycle measured before the one select() decides with. Only its moving targets are used,
// for dynamic removal: the radar sees a pedestrian or a car in some cycles and not in others, so
// the moving targets of the last few cycles find the object's LiDAR points more often than one
// cycle's. The pointers must stay valid for the call.
struct EarlierRadarCycle {
  const RadarScan* scan = nullptr;
  const EgoVelocity* ego = nullptr;
  const RadarSplit* split = nullptr;
  // As select()'s body_then_from_body_radar_time, for this cycle's time.
  Eigen::Isometry3d body_then_from_body_radar_time = Eigen::Isometry3d::Identity();
};

class InputSelector {
 public:
  // Earlier cycles used per scan; more are ignored and counted.
  static constexpr std::size_t kMaxEarlierCycles = 16;

  // Allocates every buffer. Throws std::invalid_argument naming the bad key on a bad config.
  InputSelector(const SelectorConfig& config, const Eigen::Isometry3d& body_from_lidar,
                const Eigen::Isometry3d& body_from_radar);
  InputSelector(const InputSelector&) = delete;
  InputSelector& operator=(const InputSelector&) = delete;
  InputSelector(InputSelector&&) = delete;
  InputSelector& operator=(InputSelector&&) = delete;

  // One LiDAR scan with the radar cycle nearest to it, that cycle's ego-velocity and split.
  // body_then_from_body_radar_time maps body-frame points at the radar's time into the body
  // frame at the scan's end (body_motion_between(imu, radar.time_ns, scan.end_ns, v)), so a
  // radar point goes into the LiDAR frame at scan end by
  //   p_lidar = lidar_from_body * body_then_from_body_radar_time * body_from_radar * p_radar.
  // earlier: cycles before `radar`, any order; those measured more than dynamic.memory_s before
  // the scan's end, or without a valid ego-velocity, are skipped.
  // The result stays valid until the next call. Never allocates.
  const FusionInput& select(const LidarScan& scan, const RadarScan& radar, const EgoVelocity& ego,
                            const RadarSplit& split,
                            const Eigen::Isometry3d& body_then_from_body_radar_time,
                            std::span<const EarlierRadarCycle> earlier = {}) noexcept;

  // Forgets the decisions (back to LiDAR usable, no sector degraded).
  void reset() noexcept { detector_.reset(); }

  const FusionInput& output() const noexcept { return out_; }
  const SelectorConfig& config() const noexcept { return config_; }
  const RadarSectors& sectors() const noexcept { return sectors_; }

 private:
  void transform_static(const RadarScan& radar, const RadarSplit& split) noexcept;
  void drop_degraded_sectors(std::span<const LidarPoint> lidar) noexcept;
  void remove_dynamic(std::span<const LidarPoint> lidar, const RadarScan& radar,
                      const EgoVelocity& ego, const RadarSplit& split,
                      std::span<const EarlierRadarCycle> earlier, TimeNs scan_middle,
                      bool grid_built) noexcept;
  // Appends one cycle's moving targets to pooled_, tagged `cycle`, in the LiDAR frame at scan
  // end, each moved along its line of sight by its own radial ground speed to the scan's middle.
  void add_dynamic_targets(const RadarScan& radar, const EgoVelocity& ego, const RadarSplit& split,
                           const Eigen::Isometry3d& lidar_from_radar, TimeNs scan_middle,
                           std::uint32_t cycle) noexcept;
  void emit_lidar(std::span<const LidarPoint> lidar) noexcept;
  // Radar static points, all or only those in degraded sectors.
  void emit_radar(const RadarScan& radar, TimeNs scan_start, bool degraded_sectors_only) noexcept;

  SelectorConfig config_;
  Eigen::Isometry3d lidar_from_body_;
  Eigen::Isometry3d body_from_radar_;
  RadarSectors sectors_;
  DegeneracyDetector detector_;
  DynamicPointFilter filter_;
  // Over the scan, for matching radar static points (3-D, d_th1) and for dynamic removal (xy,
  // R_thres, over the grid's z cells): one build per scan serves both.
  PointGrid grid_;
  // Over the scan, for the line-of-sight rule; built only when that rule is in use.
  RangeImage range_image_;
  std::unique_ptr<std::uint8_t[]> keep_;  // per scan point: 1 while it is to be used
  FusionInput out_;

  // This scan's transform from the radar frame at radar time to the LiDAR frame at scan end.
  Eigen::Isometry3d lidar_from_radar_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix3f lidar_from_radar_r_ = Eigen::Matrix3f::Identity();
  Eigen::Vector3f lidar_from_radar_t_ = Eigen::Vector3f::Zero();

  // The static radar points of this scan, and which radar target each one is.
  std::array<StaticTarget, RadarScan::kCapacity> static_targets_{};
  std::array<std::uint16_t, RadarScan::kCapacity> static_radar_index_{};
  std::size_t static_size_ = 0;
  // Moving targets of this scan's cycle and the earlier ones, then those that remove points.
  static constexpr std::size_t kMaxDynamicTargets = RadarScan::kCapacity * (kMaxEarlierCycles + 1);
  std::array<CycleTarget, kMaxDynamicTargets> pooled_{};
  std::size_t pooled_size_ = 0;
  std::array<DynamicTarget, kMaxDynamicTargets> dynamic_targets_{};
};

}  // namespace lrodom::core
