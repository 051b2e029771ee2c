#pragma once
// All smoke in a scenario and what it does to one LiDAR ray.
//
// A ray towards a surface at distance D crosses smoke of optical depth tau (the sum over the
// volumes). By Beer-Lambert it reaches the surface and comes back as usual with probability
// exp(-tau); otherwise it meets the smoke first. The model draws where: the optical depth at the
// first interaction is exponentially distributed (the same law), so with one uniform u,
// tau* = -ln(1 - u), and the ray interacts iff tau* < tau, which happens with probability
// 1 - exp(-tau), at the distance where the cumulative optical depth reaches tau*. That is the
// exact free-path distribution along piecewise-uniform smoke: dense, near smoke stops rays early.
//
// Of the rays that interact, a share `early_return_share` comes back from that point with a low
// reflectivity (the particles' backscatter is weak, but close smoke clears the detector's
// threshold); the rest are lost (scattered away, no return). 0.4 is chosen, not measured: the
// paper's smoke scans show both missing sectors and a haze of near points; a scenario may change
// it. Surviving returns keep their surface's reflectivity; their energy loss is the LiDAR model's
// concern (it decides drop-outs on dark surfaces).
//
// Randomness: decide() draws from the generator only for rays that cross smoke (one uniform to
// decide and place the interaction, then one for the split and one for the reflectivity), from
// the generator's raw 64-bit output, so a seed gives the same result on every standard library.

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "core/common/time.hpp"
#include "tools/sim/scene/smoke_volume.hpp"
#include "tools/sim/world/ray.hpp"

namespace lrodom::sim {

struct SmokeReturnModel {
  double early_return_share = 0.4;    // of the rays stopped by smoke; the rest are lost
  std::uint8_t min_reflectivity = 1;  // VLP-16 scale; early returns draw uniformly from
  std::uint8_t max_reflectivity = 8;  // [min, max], well below any painted surface
};

enum class SmokeFate : std::uint8_t {
  kClear,        // the ray reaches its surface (or range) as if there were no smoke
  kLost,         // no return at all
  kEarlyReturn,  // a return from inside the plume, at `distance`, with `reflectivity`
};

struct SmokeOutcome {
  SmokeFate fate = SmokeFate::kClear;
  float distance = 0.0f;          // kEarlyReturn only
  std::uint8_t reflectivity = 0;  // kEarlyReturn only
  double optical_depth = 0.0;     // of the whole segment to the surface
};

class SmokeField {
 public:
  // Bounds the per-ray work and lets decide() sort chords on the stack.
  static constexpr std::size_t kMaxVolumes = 16;

  SmokeField() = default;
  // Throws std::invalid_argument with more than kMaxVolumes volumes, an early_return_share
  // outside [0, 1] or min_reflectivity > max_reflectivity.
  explicit SmokeField(std::vector<SmokeVolume> volumes, const SmokeReturnModel& model = {});

  // Sum over the volumes of their optical depth along [d0, d1] at time t (overlaps add up).
  double optical_depth(const Ray& ray, double d0, double d1, TimeNs t) const noexcept;
  // Beer-Lambert: the fraction of light that crosses [d0, d1].
  double transmission(const Ray& ray, double d0, double d1, TimeNs t) const noexcept;

  // The fate of a ray whose surface lies at surface_distance (pass the maximum range for a ray
  // that hits nothing: smoke can still return it early). See the file comment for the model.
  SmokeOutcome decide(const Ray& ray, float surface_distance, TimeNs t,
                      std::mt19937_64& rng) const noexcept;

  std::size_t size() const noexcept { return volumes_.size(); }

 private:
  std::vector<SmokeVolume> volumes_;
  SmokeReturnModel model_;
};

}  // namespace lrodom::sim
