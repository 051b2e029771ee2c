#pragma once
// Spinning LiDAR models lrodom understands. Lives in core so scans can say what made them
// without core depending on the drivers.

#include <array>
#include <cstdint>
#include <string_view>

#include "core/common/enum_name.hpp"

namespace lrodom::core {

enum class LidarModel : std::uint8_t { kUnknown, kVlp16, kPuckHiRes, kHdl32e, kVlp32c };

enum class ReturnMode : std::uint8_t { kUnknown, kStrongest, kLast, kDual };

// Names in lrodomd.yaml (`sensors.lidar.model`, `sensors.lidar.return_mode`).
inline constexpr std::array<EnumName<LidarModel>, 4> kLidarModelNames{{
    {"vlp16", LidarModel::kVlp16},
    {"puck_hires", LidarModel::kPuckHiRes},
    {"hdl32e", LidarModel::kHdl32e},
    {"vlp32c", LidarModel::kVlp32c},
}};
inline constexpr std::array<EnumName<ReturnMode>, 3> kReturnModeNames{{
    {"strongest", ReturnMode::kStrongest},
    {"last", ReturnMode::kLast},
    {"dual", ReturnMode::kDual},
}};

constexpr std::string_view to_string(LidarModel m) {
  switch (m) {
    case LidarModel::kVlp16: return "VLP-16";
    case LidarModel::kPuckHiRes: return "Puck Hi-Res";
    case LidarModel::kHdl32e: return "HDL-32E";
    case LidarModel::kVlp32c: return "VLP-32C";
    case LidarModel::kUnknown: break;
  }
  return "unknown";
}

constexpr std::string_view to_string(ReturnMode m) {
  switch (m) {
    case ReturnMode::kStrongest: return "strongest";
    case ReturnMode::kLast: return "last";
    case ReturnMode::kDual: return "dual";
    case ReturnMode::kUnknown: break;
  }
  return "unknown";
}

}  // namespace lrodom::core
