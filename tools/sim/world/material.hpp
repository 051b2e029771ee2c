#pragma once

#include <cstdint>

namespace lrodom::sim {

// What a surface looks like to the sensors. The LiDAR model turns reflectivity into intensity and
// drop-outs; the radar model draws targets weighted by RCS.
struct Material {
  std::uint8_t lidar_reflectivity = 100;  // the VLP-16's calibrated reflectivity scale, 0..255
  float radar_rcs_dbsm = 0.0f;            // radar cross-section of the surface, dBsm
  // Chance that a LiDAR ray entering this primitive passes it unhindered (foliage). 0 is opaque:
  // casting stops there.
  float lidar_pass_probability = 0.0f;

  bool opaque() const noexcept { return lidar_pass_probability <= 0.0f; }
};

}  // namespace lrodom::sim
