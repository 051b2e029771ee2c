#include "tools/sim/lidar/lidar_return_model.hpp"

#include <algorithm>
#include <cmath>

namespace lrodom::sim {

double dropout_probability(const LidarReturnModelConfig& config, std::uint8_t reflectivity,
                           double cos_incidence) noexcept {
  if (!config.dropouts) return 0.0;
  // Velodyne's scale puts retro-reflectors above 100: they return strongly at any angle.
  if (reflectivity > 100) return 0.0;
  const double strength = reflectivity / 100.0 * std::clamp(cos_incidence, 0.0, 1.0);
  return std::exp(-strength / config.dropout_scale);
}

std::uint8_t reported_reflectivity(const LidarReturnModelConfig& config, std::uint8_t reflectivity,
                                   double cos_incidence) noexcept {
  const double factor =
      1.0 - config.incidence_falloff * (1.0 - std::clamp(cos_incidence, 0.0, 1.0));
  return static_cast<std::uint8_t>(std::clamp(std::round(reflectivity * factor), 0.0, 255.0));
}

}  // namespace lrodom::sim
