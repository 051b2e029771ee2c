#include "core/fusion/dynamic_point_filter.hpp"

namespace lrodom::core {

DynamicFilterStats DynamicPointFilter::remove(std::span<const DynamicTarget> targets,
                                              const PointGrid& grid, std::span<std::uint8_t> keep,
                                              std::span<std::uint32_t> removed_out) const noexcept {
  DynamicFilterStats stats;
  std::size_t written = 0;
  const float extent_var = config_.object_extent_sigma_m * config_.object_extent_sigma_m;
  for (const DynamicTarget& t : targets) {
    const Eigen::Matrix2f c = t.covariance + extent_var * Eigen::Matrix2f::Identity();
    const float det = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0);
    if (!(c(0, 0) > 0.0f) || !(det > 0.0f)) {
      ++stats.singular_targets;
      continue;
    }
    // Closed-form inverse of a symmetric 2 x 2 (the off-diagonals averaged against rounding).
    const float off = 0.5f * (c(0, 1) + c(1, 0));
    const float i00 = c(1, 1) / det;
    const float i11 = c(0, 0) / det;
    const float i01 = -off / det;
    grid.for_each_within_xy(t.xy, config_.radius_m, [&](std::uint32_t i, const Eigen::Vector2f& d) {
      if (i >= keep.size() || keep[i] == 0) return;
      ++stats.candidates;
      const float m = i00 * d.x() * d.x() + 2.0f * i01 * d.x() * d.y() + i11 * d.y() * d.y();
      if (!(m < config_.gate_sq)) return;
      keep[i] = 0;
      ++stats.removed;
      if (written < removed_out.size()) {
        removed_out[written++] = i;
      } else {
        ++stats.removed_overflow;
      }
    });
  }
  return stats;
}

}  // namespace lrodom::core
