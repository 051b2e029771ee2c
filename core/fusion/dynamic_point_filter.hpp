#pragma once
// Dynamic-point removal (the paper's Algorithm 1, lines on R_thres / d_th2): LiDAR points that
// lie on a moving object seen by the radar are removed before they reach the odometry's map.
//
// Both clouds are projected onto the LiDAR frame's xy plane. For each moving radar point, the
// LiDAR points within R_thres in xy are candidates; a candidate is removed when its squared
// Mahalanobis distance to the radar point, under the radar point's 2 x 2 xy covariance, is
// below d_th2^2. The plane, not 3-D, because the radar's elevation is its poorest coordinate and
// a person or car spans the LiDAR's beams vertically.
//
// Beyond the paper, an object-extent prior (object_extent_sigma_m = s > 0): the gate uses
// C_xy + s^2 I instead of C_xy. The radar's covariance says where the reflecting spot is, and it
// is small (at 10 m, 0.09 m across by 0.02 m along the ray), but the spot is somewhere on an
// object whose LiDAR points spread over all of it (a pedestrian about 0.5 m, a car 4.5 x 1.8 m):
// with the paper's gate only LiDAR points almost on the radar point are removed. R_thres still
// bounds the candidates, so a large s makes the test "within R_thres" and no more.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/fusion/point_grid.hpp"

namespace lrodom::core {

struct DynamicFilterConfig {
  float radius_m = 1.0f;  // R_thres, xy distance for a candidate
  float gate_sq = 9.21f;  // d_th2^2: chi-square, 2 degrees of freedom, 0.99
  // s, added as s^2 I to the xy covariance; 0: the paper. Measured on `smoke` (scan mode,
  // line-of-sight defaults, one radar cycle per scan), LiDAR points on moving objects in the
  // radar's view removed / static points wrongly removed: s = 0: 0.32 / 0.08 %; 0.3: 0.59 /
  // 0.53 %; 0.5 and 0.8: 0.59 / 0.56 % (R_thres caps the gate at 1 m); R_thres 2 m with s 0.7:
  // 0.60 / 1.36 %.
  float object_extent_sigma_m = 0.3f;
  // Moving targets of earlier radar cycles measured at most this long before the scan's end are
  // used too (0: this scan's cycle only, the paper). Every target is carried along its line of
  // sight by its radial ground speed to the scan's middle, the one component of the object's
  // motion the radar measures. Why: the simulated radar reports a moving target in about 15 % of
  // its cycles, so one cycle misses most scans' pedestrians. Measured on `carpark` (seed 1,
  // recall in the radar's view / static wrongly removed): 0 s: 0.59 / 0.48 %; 0.25 s: 0.76 /
  // 1.9 %, 0.5 s: 0.80 / 3.4 %, 1 s: 0.82 / 5.2 % without confirmation; with it, below.
  float memory_s = 0.5f;
  // When an earlier cycle is in use, a moving target removes points only when a moving target
  // of another cycle lies within this xy distance of it (0: no confirmation); see
  // moving_target_confirmation.hpp. On `carpark` with memory 0.5 s: 0.7 m: 0.74 / 0.67 %;
  // 1.0 m: 0.74 / 0.87 %; 2.0 m: 0.77 / 1.44 %; memory 0.4 s, 0.7 m: 0.72 / 0.52 %;
  // memory 0.7 s, 0.7 m: 0.76 / 1.02 %. Of the points still missed, about 18 % of all in view
  // have no moving radar target within 4 m in any cycle of the last second: no radar-driven
  // rule reaches them.
  float confirm_radius_m = 0.7f;
};

// One moving radar point in the LiDAR frame's xy plane.
struct DynamicTarget {
  Eigen::Vector2f xy;
  // xy block of the point's covariance rotated into the LiDAR frame, without the extent prior
  // (the filter adds it).
  Eigen::Matrix2f covariance;
};

struct DynamicFilterStats {
  std::uint32_t removed = 0;
  std::uint32_t candidates = 0;        // LiDAR points within R_thres of some target (with repeats)
  std::uint32_t singular_targets = 0;  // covariance not positive definite: target skipped
  std::uint32_t removed_overflow = 0;  // removed points not listed: the output span was full
};

class DynamicPointFilter {
 public:
  explicit DynamicPointFilter(const DynamicFilterConfig& config) noexcept : config_(config) {}

  // grid: built over the LiDAR scan (either plane). keep[i] != 0 marks scan point i as in
  // use; removed points get keep[i] = 0 and their index appended to removed_out (each index at
  // most once, in the order found). A point not kept is never a candidate.
  DynamicFilterStats remove(std::span<const DynamicTarget> targets, const PointGrid& grid,
                            std::span<std::uint8_t> keep,
                            std::span<std::uint32_t> removed_out) const noexcept;

  const DynamicFilterConfig& config() const noexcept { return config_; }

 private:
  DynamicFilterConfig config_;
};

}  // namespace lrodom::core
