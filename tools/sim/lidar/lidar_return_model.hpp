#pragma once
// What becomes of a beam that meets a surface: whether the sensor sees the echo, and the
// reflectivity it reports. Pure functions of the surface and the geometry.
//
// Drop-out rule: the echo's strength relative to a head-on, 100-reflectivity target is
//   s = (reflectivity / 100) * cos(incidence),
// (a diffuse surface returns in proportion to its albedo and to the cosine of the incidence
// angle), and the return is missed with probability exp(-s / dropout_scale). With the default
// scale 0.02: a white wall head-on never drops (e^-50), a dark (10) surface head-on drops 0.7 %,
// asphalt (20) seen at the 3 deg grazing angle of the VLP-16's -3 deg laser on flat ground
// drops 60 %, black rubber (2) drops 37 % even head-on. Retro-reflectors (101..255) never drop.
// Range is not part of the rule (a real echo also weakens with range): the simulator cuts beams
// at the data sheet's 100 m instead, which keeps the rule to two documented factors.
//
// Reported reflectivity: the material's calibrated value (Velodyne calibrates out range),
// times 1 - falloff * (1 - cos(incidence)): a mild fall at grazing angles, as the calibration
// assumes head-on targets.

#include <cstdint>

namespace lrodom::sim {

struct LidarReturnModelConfig {
  bool dropouts = true;
  double dropout_scale = 0.02;     // echo strength at which 1/e of the returns are missed
  double incidence_falloff = 0.3;  // reflectivity lost at a 90 deg incidence, fraction
};

// `cos_incidence` is |cos| of the angle between the beam and the surface normal, 0..1.
double dropout_probability(const LidarReturnModelConfig& config, std::uint8_t reflectivity,
                           double cos_incidence) noexcept;

std::uint8_t reported_reflectivity(const LidarReturnModelConfig& config, std::uint8_t reflectivity,
                                   double cos_incidence) noexcept;

}  // namespace lrodom::sim
