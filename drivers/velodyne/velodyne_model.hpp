#pragma once
// Per-model geometry and firing timing of the supported Velodyne sensors, from the sensors'
// user manuals (laser elevation tables, azimuth offsets, firing time offsets). Facts only; the
// arithmetic that uses them lives in packet_decoder.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/common/lidar_model.hpp"
#include "drivers/velodyne/velodyne_packet.hpp"

namespace lrodom::drivers::velodyne {

struct ModelSpec {
  core::LidarModel model;
  std::uint8_t product_id;
  std::uint8_t lasers;      // 16 or 32
  float distance_unit_m;    // size of one distance count
  // Time from the start of one block's firing to the next block's, in single-return mode. All
  // firing times of these sensors are whole nanoseconds.
  std::uint32_t block_duration_ns;
  // Per laser id (0..lasers-1): vertical angle and the horizontal offset of its beam.
  std::array<float, 32> elevation_deg;
  std::array<float, 32> azimuth_offset_deg;
  // Firing time of record k (0..31) within its block, relative to the block's first firing.
  std::array<std::uint32_t, 32> record_time_ns;
  // Ring of a laser: its rank when the lasers are sorted by elevation, 0 = lowest.
  std::array<std::uint8_t, 32> ring_of_laser;
  // Derived once from the tables above, for the decoder's inner loop.
  std::array<float, 32> cos_elevation;
  std::array<float, 32> sin_elevation;
  std::array<std::int16_t, 32> azimuth_offset_cdeg;
  std::array<float, 32> record_fraction;  // record_time_ns / block_duration_ns

  // Laser id of record k: VLP-16 class sensors fire their 16 lasers twice per block.
  std::uint8_t laser_of_record(std::size_t k) const noexcept {
    return static_cast<std::uint8_t>(k % lasers);
  }
};

inline constexpr core::LidarModel kSupportedModels[] = {
    core::LidarModel::kVlp16, core::LidarModel::kPuckHiRes, core::LidarModel::kHdl32e,
    core::LidarModel::kVlp32c};

// The spec of a model, or nullptr for kUnknown.
const ModelSpec* find_model_spec(core::LidarModel model) noexcept;

// The model a product id announces, or kUnknown.
core::LidarModel model_from_product_id(std::uint8_t product_id) noexcept;

// Parses "vlp16", "puck-hires", "hdl32e", "vlp32c" (case-insensitive, '-' and '_' ignored).
std::optional<core::LidarModel> parse_model_name(std::string_view name);

}  // namespace lrodom::drivers::velodyne
