#pragma once
// The voxel-grid filter applied to each deskewed scan before registration: one point per
// occupied voxel, the centroid of the voxel's points, as FAST-LIO2's voxel-grid filter (PCL's
// VoxelGrid) gives. The centroid averages the range noise of a dense voxel down; a voxel that
// straddles two surfaces (a wall's foot) gets a point off both, by up to a quarter of the voxel,
// and the filter's residual test treats it as it does in FAST-LIO2.
//
// Output order: voxels in the order of their first point in the input, so the same scan gives
// the same points in the same order on every run, and scan order (by firing time) survives.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "core/common/lidar_point.hpp"
#include "core/lio/voxel_table.hpp"

namespace lrodom::core {

struct VoxelDownsampleConfig {
  // FAST-LIO2's filter_size_surf for outdoor scans: about 3,000 to 10,000 points remain of a
  // VLP-16 turn, enough constraints for the filter at a per-scan cost it can meet.
  float voxel_size_m = 0.5f;
  // Output capacity. 60,000: a VLP-16 turn at 5 Hz is about 58,000 points (the selector's
  // max_lidar_points), so even a scan with every point in a voxel of its own fits. Memory: 16
  // bytes per point plus 16 per hash slot (2^17 slots, 2 MB, cleared once per scan).
  std::size_t max_voxels = 60000;
};

// Throws std::invalid_argument naming the first bad key (voxel_downsample.<field>), its value
// and what is allowed.
void validate(const VoxelDownsampleConfig& config);

// What one downsample() did; every input point is counted in exactly one of used,
// dropped_overflow and dropped_invalid.
struct DownsampleStats {
  std::uint32_t output = 0;  // voxels, i.e. points written
  std::uint32_t used = 0;    // input points averaged into them
  // Input points whose voxel would have been past max_voxels; points of voxels already started
  // are still averaged in.
  std::uint32_t dropped_overflow = 0;
  std::uint32_t dropped_invalid = 0;  // non-finite, or beyond the +-2^30 voxel index range
};

class VoxelDownsampler {
 public:
  // Allocates all storage. Throws std::invalid_argument on a bad config (see validate()).
  explicit VoxelDownsampler(const VoxelDownsampleConfig& config);
  VoxelDownsampler(const VoxelDownsampler&) = delete;
  VoxelDownsampler& operator=(const VoxelDownsampler&) = delete;
  VoxelDownsampler(VoxelDownsampler&&) = delete;
  VoxelDownsampler& operator=(VoxelDownsampler&&) = delete;

  // Replaces the output with the centroids of `points`' voxels (x, y, z only).
  DownsampleStats downsample(std::span<const LidarPoint> points) noexcept;

  // The last downsample()'s points, valid until the next call.
  std::span<const Eigen::Vector3f> points() const noexcept { return {points_.get(), size_}; }
  const VoxelDownsampleConfig& config() const noexcept { return config_; }

 private:
  VoxelDownsampleConfig config_;
  float inv_voxel_size_ = 1.0f;
  VoxelTable table_;                           // key -> output index
  std::unique_ptr<Eigen::Vector3f[]> points_;  // sums while averaging, then centroids
  std::unique_ptr<std::uint32_t[]> counts_;
  std::size_t size_ = 0;
};

}  // namespace lrodom::core
