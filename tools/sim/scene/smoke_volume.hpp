#pragma once
// One smoke plume: a uniform-density ellipsoid or box whose density follows a time profile and
// whose centre drifts with the wind.
//
// Uniform density inside the shape keeps the optical depth analytic: along a ray segment it is
// the extinction coefficient times the chord length of the segment inside the shape (the
// ray-quadric or ray-slab intersection, clipped to the segment). A real plume's soft edge and
// turbulence are left out; several overlapping volumes give a coarser, layered plume.
//
// Density profile (extinction coefficient k, 1/m):
//   k = 0 before start_ns, rises linearly to peak over ramp_up_s, stays at peak for hold_s,
//   falls linearly to 0 over fade_s and is 0 after.
// For scale (Koschmieder, 2 % contrast): visibility ~ 3.9 / k, so k = 0.5 1/m is ~8 m
// visibility and a 4 m chord already transmits only exp(-2) = 14 %.
//
// Wind: centre(t) = center + wind * (t - start_ns), for all t; the shape does not spread or turn.
// Smoke only affects LiDAR: the radar's wavelength passes it.

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "core/common/time.hpp"
#include "tools/sim/world/ray.hpp"

namespace lrodom::sim {

using core::TimeNs;

enum class PlumeShape : std::uint8_t { kEllipsoid, kBox };

struct DensityProfile {
  TimeNs start_ns = 0;
  double ramp_up_s = 5.0;
  double hold_s = 20.0;
  double fade_s = 5.0;
  double peak_extinction_per_m = 0.5;

  // The extinction coefficient at time t (1/m).
  double extinction(TimeNs t) const noexcept;
};

struct SmokeVolumeConfig {
  PlumeShape shape = PlumeShape::kEllipsoid;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // at density.start_ns, world frame
  // Ellipsoid: the radii along world x, y, z. Box: the half-sizes along world x, y, z (axis-
  // aligned; elongate it along the wind to get a plume).
  Eigen::Vector3d extent{5.0, 5.0, 3.0};
  Eigen::Vector3d wind_mps = Eigen::Vector3d::Zero();
  DensityProfile density;
};

// The part [enter, exit] of a ray segment inside a volume, as distances along the ray.
struct Chord {
  double enter;
  double exit;
  double length() const noexcept { return exit - enter; }
};

class SmokeVolume {
 public:
  // Throws std::invalid_argument on a non-positive extent, a negative duration or density.
  explicit SmokeVolume(const SmokeVolumeConfig& config);

  Eigen::Vector3d center(TimeNs t) const noexcept;
  double extinction(TimeNs t) const noexcept { return config_.density.extinction(t); }

  // The part of the ray between distances d0 <= d1 that lies inside the volume at time t;
  // nullopt if none, or only a single point (a tangent ray).
  std::optional<Chord> chord(const Ray& ray, double d0, double d1, TimeNs t) const noexcept;

  // tau = integral of k along the segment = k(t) * chord length (dimensionless).
  double optical_depth(const Ray& ray, double d0, double d1, TimeNs t) const noexcept;

  const SmokeVolumeConfig& config() const noexcept { return config_; }

 private:
  SmokeVolumeConfig config_;
};

}  // namespace lrodom::sim
