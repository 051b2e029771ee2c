#pragma once
// What one simulated radar target really is, for the labels file and for tests: its kind, the
// primitive it came from, its noise-free geometry and the values sent on the bus.

#include <Eigen/Core>
#include <cstdint>
#include <limits>

#include "tools/sim/wire/smartmicro_encoder.hpp"

namespace lrodom::sim {

enum class RadarTargetKind : std::uint8_t {
  kSurface,  // a real scatterer on a world primitive or a moving object
  kGhost,    // a multipath image of a surface target behind a wall
  kClutter,  // a spurious detection with no physical cause
};

inline constexpr std::uint32_t kNoPrimitive = std::numeric_limits<std::uint32_t>::max() - 1;

struct RadarTargetTruth {
  RadarTargetKind kind = RadarTargetKind::kSurface;
  // The primitive hit (World's id, World::kGroundId for the ground, or a MovingObjects id); for a
  // ghost, the primitive of the target it mirrors; kNoPrimitive for clutter.
  std::uint32_t primitive_id = kNoPrimitive;
  bool moving = false;  // the point hit had a non-zero world velocity
  // Noise-free, radar frame: the scatterer (a ghost: the image; clutter: what it reports).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double range_m = 0;
  double azimuth_rad = 0;
  double elevation_rad = 0;
  double radial_speed_mps = 0;
  // What the frames carry, noise included, before the layout's quantisation.
  SmartmicroTarget measured;
};

}  // namespace lrodom::sim
