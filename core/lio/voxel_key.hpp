#pragma once
// The integer index of the voxel holding a point, and the hash both voxel tables probe with
// (the local map's and the downsampler's).

#include <Eigen/Core>
#include <cmath>
#include <cstdint>

namespace lrodom::core {

// Voxel (i, j, k) spans [i, i + 1) x [j, j + 1) x [k, k + 1) voxel sizes: a coordinate on a
// boundary belongs to the voxel above it, and -0.1 lies in voxel -1, not 0.
struct VoxelKey {
  std::int32_t x = 0;
  std::int32_t y = 0;
  std::int32_t z = 0;
  friend bool operator==(const VoxelKey&, const VoxelKey&) = default;
};

// Indices stay within +-2^30, so a key plus a small neighbour offset never overflows int32.
inline constexpr float kVoxelIndexLimit = 1073741824.0f;  // 2^30

// floor(v) for |v| < 2^30. Not std::floor: without SSE4.1 that is a library call, and this runs
// once per coordinate of every point. Exact: a float of magnitude >= 2^23 is an integer already,
// and below that the truncated value converts back to float exactly.
inline std::int32_t floor_to_int(float v) noexcept {
  const auto t = static_cast<std::int32_t>(v);
  return v < static_cast<float>(t) ? t - 1 : t;
}

// The key of the voxel holding p, for voxels of size 1 / inv_size: floor(p * inv_size) per axis
// (exact for power-of-two sizes; otherwise a point within float rounding of a boundary may fall
// on either side). False, with key untouched, when a coordinate is not finite or its index
// would be beyond +-2^30 (1e9 m with 1 m voxels).
inline bool voxel_key_of(const Eigen::Vector3f& p, float inv_size, VoxelKey& key) noexcept {
  const Eigen::Vector3f s = p * inv_size;
  // Written so that NaN fails too.
  if (!(std::abs(s.x()) < kVoxelIndexLimit && std::abs(s.y()) < kVoxelIndexLimit &&
        std::abs(s.z()) < kVoxelIndexLimit)) {
    return false;
  }
  key = VoxelKey{floor_to_int(s.x()), floor_to_int(s.y()), floor_to_int(s.z())};
  return true;
}

// 64-bit hash of a key. The three odd multipliers (Teschner et al.'s spatial hash) mix the axes;
// the multiplication by 2^64 / phi (Fibonacci hashing) then carries every input bit into the
// top bits, which are the ones a table of 2^b slots uses.
inline std::uint64_t voxel_hash(const VoxelKey& key) noexcept {
  const auto u = [](std::int32_t v) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v));
  };
  const std::uint64_t mixed =
      (u(key.x) * 73856093ull) ^ (u(key.y) * 19349669ull) ^ (u(key.z) * 83492791ull);
  return mixed * 0x9E3779B97F4A7C15ull;
}

// The slot a key's probe starts at in a table of 2^slot_bits slots, 1 <= slot_bits <= 32.
inline std::uint32_t voxel_home_slot(const VoxelKey& key, unsigned slot_bits) noexcept {
  return static_cast<std::uint32_t>(voxel_hash(key) >> (64u - slot_bits));
}

}  // namespace lrodom::core
