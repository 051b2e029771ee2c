#include "tools/sim/world/height_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lrodom::sim {
namespace {

// The refinement stops once the crossing is bracketed to 0.1 mm or the ray is within 10 um of the
// surface, far below the LiDAR's 2 mm quantisation.
constexpr float kRootTolerance = 1e-4f;    // m
constexpr float kHeightTolerance = 1e-5f;  // m
constexpr int kMaxRefineSteps = 30;

float waves_at(const HeightField& ground, float x, float y) noexcept {
  float sum = 0.0f;
  for (const HeightWave& w : ground.waves) {
    sum += w.amplitude * std::sin(w.wavenumber_x * x + w.wavenumber_y * y + w.phase);
  }
  return sum;
}

}  // namespace

float HeightField::height(float x, float y) const noexcept {
  return base_height + slope_x * x + slope_y * y + waves_at(*this, x, y);
}

Eigen::Vector3f HeightField::normal(float x, float y) const noexcept {
  float dx = slope_x;
  float dy = slope_y;
  for (const HeightWave& w : waves) {
    const float c = w.amplitude * std::cos(w.wavenumber_x * x + w.wavenumber_y * y + w.phase);
    dx += c * w.wavenumber_x;
    dy += c * w.wavenumber_y;
  }
  return Eigen::Vector3f(-dx, -dy, 1.0f).normalized();
}

std::optional<SurfaceHit> intersect(const HeightField& ground, const Ray& ray,
                                    float max_distance) noexcept {
  const Eigen::Vector3f& o = ray.origin;
  const Eigen::Vector3f& d = ray.direction;
  // f(t) = ray height above the ground = lin0 + lin1 t - waves(t), with |waves| <= amplitude and
  // |d waves / dt| <= rate along this ray.
  const float lin0 = o.z() - (ground.base_height + ground.slope_x * o.x() + ground.slope_y * o.y());
  const float lin1 = d.z() - (ground.slope_x * d.x() + ground.slope_y * d.y());
  float amplitude = 0.0f;
  float rate = 0.0f;
  for (const HeightWave& w : ground.waves) {
    amplitude += std::abs(w.amplitude);
    rate += std::abs(w.amplitude * (w.wavenumber_x * d.x() + w.wavenumber_y * d.y()));
  }
  const auto hit_at = [&](float t) {
    const Eigen::Vector3f p = o + t * d;
    return SurfaceHit{t, ground.normal(p.x(), p.y())};
  };
  if (amplitude == 0.0f) {
    if (lin1 == 0.0f) return lin0 == 0.0f ? std::optional(hit_at(0.0f)) : std::nullopt;
    const float t = -lin0 / lin1;
    if (t < 0.0f || t > max_distance) return std::nullopt;
    return hit_at(t);
  }
  // A crossing needs |lin0 + lin1 t| <= amplitude: the ray is within the waves' band. The march
  // does not depend on max_distance, so the crossing found does not either: a search cut short by
  // a nearer solid agrees exactly with a full one.
  float t_lo = 0.0f;
  float t_hi = std::numeric_limits<float>::infinity();
  if (lin1 == 0.0f) {
    if (std::abs(lin0) > amplitude) return std::nullopt;
  } else {
    const float ta = (amplitude - lin0) / lin1;
    const float tb = (-amplitude - lin0) / lin1;
    t_lo = std::max(t_lo, std::min(ta, tb));
    t_hi = std::min(t_hi, std::max(ta, tb));
  }
  if (t_lo > t_hi || t_lo > max_distance) return std::nullopt;
  const float bound = std::abs(lin1) + rate;
  const auto f = [&](float t) {
    return lin0 + lin1 * t - waves_at(ground, o.x() + t * d.x(), o.y() + t * d.y());
  };
  // March from the band's near edge; |f| / bound is how far f cannot change sign.
  float lo = t_lo;
  float f_lo = f(lo);
  if (f_lo == 0.0f) return hit_at(lo);
  // Level with the plane and along a contour line of every wave, the ray's height above the
  // ground never changes.
  if (bound == 0.0f) return std::nullopt;
  const bool above = f_lo > 0.0f;
  float hi = lo;
  float f_hi = f_lo;
  for (;;) {
    if (lo >= t_hi || lo > max_distance) return std::nullopt;
    hi = std::min(t_hi, lo + std::max(std::abs(f_lo) / bound, kMinGroundStep));
    f_hi = f(hi);
    if ((f_hi > 0.0f) != above || f_hi == 0.0f) break;
    lo = hi;
    f_lo = f_hi;
  }
  // The sign changes within (lo, hi]: Illinois regula falsi, which converges superlinearly where
  // bisection would spend a dozen more wave evaluations.
  float root = hi;
  int kept = 0;  // the end the last step kept (1: hi, -1: lo); halving a twice-kept value
                 // stops that end stalling
  for (int i = 0; i < kMaxRefineSteps && f_hi != 0.0f && hi - lo > kRootTolerance; ++i) {
    root = std::clamp((lo * f_hi - hi * f_lo) / (f_hi - f_lo), lo, hi);
    const float f_root = f(root);
    if (std::abs(f_root) <= kHeightTolerance) break;
    if ((f_root > 0.0f) == above) {
      lo = root;
      f_lo = f_root;
      if (kept == 1) f_hi *= 0.5f;
      kept = 1;
    } else {
      hi = root;
      f_hi = f_root;
      if (kept == -1) f_lo *= 0.5f;
      kept = -1;
    }
  }
  if (root > max_distance) return std::nullopt;
  return hit_at(root);
}

}  // namespace lrodom::sim
