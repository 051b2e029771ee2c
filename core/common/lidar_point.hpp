#pragma once

#include <cstdint>

namespace lrodom::core {

// Which echo of a laser pulse a point is. Single-return modes give kStrongest or kLast; dual
// mode gives both, and kStrongestAndLast when the two coincide.
enum class EchoKind : std::uint8_t { kStrongest, kLast, kStrongestAndLast };

// One LiDAR return in the sensor frame (x forward, y left, z up; metres). 24 bytes, so a full
// VLP-16 revolution at 5 Hz (about 58,000 points) fits in 1.4 MB.
struct LidarPoint {
  float x;
  float y;
  float z;
  float intensity;           // calibrated reflectivity byte, 0..255
  std::uint32_t time_offset_ns;  // firing time relative to the owning scan's start_ns
  std::uint16_t azimuth_cdeg;    // per-laser azimuth in 0.01 deg, 0..35999, clockwise seen from above
  std::uint8_t ring;             // 0 = lowest beam
  EchoKind echo;
};
static_assert(sizeof(LidarPoint) == 24);

}  // namespace lrodom::core
