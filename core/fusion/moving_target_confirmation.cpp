#include "core/fusion/moving_target_confirmation.hpp"

#include <algorithm>

namespace lrodom::core {

std::size_t confirm_across_cycles(std::span<CycleTarget> pooled, float radius_m,
                                  std::span<DynamicTarget> confirmed) noexcept {
  if (!(radius_m > 0.0f)) return 0;
  // Sorted by x, the partners of a target within the radius are a contiguous run after it.
  std::sort(pooled.begin(), pooled.end(), [](const CycleTarget& a, const CycleTarget& b) {
    return a.target.xy.x() < b.target.xy.x();
  });
  const float radius_sq = radius_m * radius_m;
  std::size_t written = 0;
  for (std::size_t i = 0; i < pooled.size() && written < confirmed.size(); ++i) {
    const CycleTarget& a = pooled[i];
    bool partner = false;
    // Backwards and forwards over the run within the radius in x.
    for (std::size_t j = i; j-- > 0 && a.target.xy.x() - pooled[j].target.xy.x() < radius_m;) {
      if (pooled[j].cycle != a.cycle &&
          (pooled[j].target.xy - a.target.xy).squaredNorm() < radius_sq) {
        partner = true;
        break;
      }
    }
    for (std::size_t j = i + 1;
         !partner && j < pooled.size() && pooled[j].target.xy.x() - a.target.xy.x() < radius_m;
         ++j) {
      partner = pooled[j].cycle != a.cycle &&
                (pooled[j].target.xy - a.target.xy).squaredNorm() < radius_sq;
    }
    if (partner) confirmed[written++] = a.target;
  }
  return written;
}

}  // namespace lrodom::core
