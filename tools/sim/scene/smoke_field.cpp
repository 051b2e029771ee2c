#include "tools/sim/scene/smoke_field.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

namespace lrodom::sim {
namespace {

// A uniform draw in [0, 1) from the top 53 bits: std::uniform_real_distribution's algorithm is
// left to each standard library, and captures must be byte-identical for a seed.
double uniform01(std::mt19937_64& rng) noexcept {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

struct Crossing {
  Chord chord;
  double extinction;
};

// The distance along the ray at which the cumulative optical depth from the first entry reaches
// target. The chords overlap arbitrarily, so walk the intervals between their end points, where
// the summed extinction is constant. target is below the total, so the walk ends inside.
double distance_at_depth(std::span<const Crossing> crossings, double target) noexcept {
  std::array<double, 2 * SmokeField::kMaxVolumes> edges{};
  std::size_t n = 0;
  for (const Crossing& c : crossings) {
    edges[n++] = c.chord.enter;
    edges[n++] = c.chord.exit;
  }
  std::sort(edges.begin(), edges.begin() + static_cast<std::ptrdiff_t>(n));
  double depth = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double a = edges[i];
    const double b = edges[i + 1];
    if (!(b > a)) continue;
    const double mid = 0.5 * (a + b);
    double k = 0.0;
    for (const Crossing& c : crossings) {
      if (c.chord.enter <= mid && mid < c.chord.exit) k += c.extinction;
    }
    if (k > 0.0 && depth + k * (b - a) >= target) return a + (target - depth) / k;
    depth += k * (b - a);
  }
  return n > 0 ? edges[n - 1] : 0.0;  // only reached through rounding at the far end
}

}  // namespace

SmokeField::SmokeField(std::vector<SmokeVolume> volumes, const SmokeReturnModel& model)
    : volumes_(std::move(volumes)), model_(model) {
  if (volumes_.size() > kMaxVolumes) {
    throw std::invalid_argument("smoke: " + std::to_string(volumes_.size()) + " volumes, at most " +
                                std::to_string(kMaxVolumes) + " allowed");
  }
  if (!(model.early_return_share >= 0.0 && model.early_return_share <= 1.0)) {
    throw std::invalid_argument("smoke: early_return_share " +
                                std::to_string(model.early_return_share) +
                                " is not a share (0..1)");
  }
  if (model.min_reflectivity > model.max_reflectivity) {
    throw std::invalid_argument("smoke: min_reflectivity is above max_reflectivity");
  }
}

double SmokeField::optical_depth(const Ray& ray, double d0, double d1, TimeNs t) const noexcept {
  double tau = 0.0;
  for (const SmokeVolume& v : volumes_) tau += v.optical_depth(ray, d0, d1, t);
  return tau;
}

double SmokeField::transmission(const Ray& ray, double d0, double d1, TimeNs t) const noexcept {
  return std::exp(-optical_depth(ray, d0, d1, t));
}

SmokeOutcome SmokeField::decide(const Ray& ray, float surface_distance, TimeNs t,
                                std::mt19937_64& rng) const noexcept {
  std::array<Crossing, kMaxVolumes> crossings{};
  std::size_t n = 0;
  double tau = 0.0;
  for (const SmokeVolume& v : volumes_) {
    const double k = v.extinction(t);
    if (k <= 0.0) continue;
    const std::optional<Chord> c = v.chord(ray, 0.0, surface_distance, t);
    if (!c) continue;
    crossings[n++] = {*c, k};
    tau += k * c->length();
  }
  SmokeOutcome outcome;
  outcome.optical_depth = tau;
  if (tau <= 0.0) return outcome;  // no draw: clear rays leave the stream untouched

  // -log1p(-u) is -ln(1 - u) without losing small u; it is finite since u < 1.
  const double depth_reached = -std::log1p(-uniform01(rng));
  if (depth_reached >= tau) return outcome;

  if (uniform01(rng) >= model_.early_return_share) {
    outcome.fate = SmokeFate::kLost;
    return outcome;
  }
  outcome.fate = SmokeFate::kEarlyReturn;
  outcome.distance = static_cast<float>(
      distance_at_depth(std::span<const Crossing>(crossings.data(), n), depth_reached));
  const int span = model_.max_reflectivity - model_.min_reflectivity + 1;
  const int pick = std::min(span - 1, static_cast<int>(uniform01(rng) * span));
  outcome.reflectivity = static_cast<std::uint8_t>(model_.min_reflectivity + pick);
  return outcome;
}

}  // namespace lrodom::sim
