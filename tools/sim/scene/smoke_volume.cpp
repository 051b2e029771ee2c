#include "tools/sim/scene/smoke_volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace lrodom::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Where the infinite line origin + t direction is inside the shape, [t0, t1]; false if nowhere.
// Double precision: the chord is a difference of two nearly equal distances for grazing rays.
bool ellipsoid_span(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                    const Eigen::Vector3d& radii, double& t0, double& t1) noexcept {
  // Scale the ellipsoid to the unit sphere; t keeps its meaning as a distance on the ray.
  const Eigen::Vector3d os = o.cwiseQuotient(radii);
  const Eigen::Vector3d ds = d.cwiseQuotient(radii);
  const double a = ds.squaredNorm();
  const double half_b = os.dot(ds);
  const double c = os.squaredNorm() - 1.0;
  const double discriminant = half_b * half_b - a * c;
  if (discriminant <= 0.0) return false;
  const double root = std::sqrt(discriminant);
  t0 = (-half_b - root) / a;
  t1 = (-half_b + root) / a;
  return true;
}

bool box_span(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& half,
              double& t0, double& t1) noexcept {
  t0 = -kInf;
  t1 = kInf;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0.0) {
      if (std::abs(o[axis]) > half[axis]) return false;
      continue;
    }
    double lo = (-half[axis] - o[axis]) / d[axis];
    double hi = (half[axis] - o[axis]) / d[axis];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
  }
  return t0 < t1;
}

}  // namespace

double DensityProfile::extinction(TimeNs t) const noexcept {
  const double s = core::to_seconds(t - start_ns);
  if (s <= 0.0) return 0.0;
  if (s < ramp_up_s) return peak_extinction_per_m * s / ramp_up_s;
  if (s <= ramp_up_s + hold_s) return peak_extinction_per_m;
  const double fading = s - ramp_up_s - hold_s;
  if (fading < fade_s) return peak_extinction_per_m * (1.0 - fading / fade_s);
  return 0.0;
}

SmokeVolume::SmokeVolume(const SmokeVolumeConfig& config) : config_(config) {
  if (!(config.extent.minCoeff() > 0.0)) {
    throw std::invalid_argument("smoke volume: every extent must be > 0 m");
  }
  const DensityProfile& p = config.density;
  if (!(p.ramp_up_s >= 0.0 && p.hold_s >= 0.0 && p.fade_s >= 0.0)) {
    throw std::invalid_argument("smoke volume: ramp_up_s, hold_s and fade_s must be >= 0 s");
  }
  if (!(p.peak_extinction_per_m >= 0.0)) {
    throw std::invalid_argument("smoke volume: peak_extinction_per_m must be >= 0 1/m");
  }
}

Eigen::Vector3d SmokeVolume::center(TimeNs t) const noexcept {
  return config_.center + config_.wind_mps * core::to_seconds(t - config_.density.start_ns);
}

std::optional<Chord> SmokeVolume::chord(const Ray& ray, double d0, double d1,
                                        TimeNs t) const noexcept {
  const Eigen::Vector3d o = ray.origin.cast<double>() - center(t);
  const Eigen::Vector3d d = ray.direction.cast<double>();
  double t0 = 0.0;
  double t1 = 0.0;
  const bool crosses = config_.shape == PlumeShape::kEllipsoid
                           ? ellipsoid_span(o, d, config_.extent, t0, t1)
                           : box_span(o, d, config_.extent, t0, t1);
  if (!crosses) return std::nullopt;
  const Chord clipped{std::max(t0, d0), std::min(t1, d1)};
  if (!(clipped.exit > clipped.enter)) return std::nullopt;
  return clipped;
}

double SmokeVolume::optical_depth(const Ray& ray, double d0, double d1, TimeNs t) const noexcept {
  const double k = extinction(t);
  if (k <= 0.0) return 0.0;
  const std::optional<Chord> c = chord(ray, d0, d1, t);
  return c ? k * c->length() : 0.0;
}

}  // namespace lrodom::sim
