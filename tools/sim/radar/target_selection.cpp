#include "tools/sim/radar/target_selection.hpp"

#include <algorithm>
#include <cmath>

namespace lrodom::sim {

double received_power_db(double rcs_dbsm, double range_m, double power_at_1m_db) noexcept {
  return power_at_1m_db + rcs_dbsm - 40.0 * std::log10(range_m);
}

void select_weighted(std::span<const double> power_db, std::size_t k, std::mt19937_64& rng,
                     std::vector<std::pair<double, std::size_t>>& keys,
                     std::vector<std::size_t>& chosen) {
  chosen.clear();
  keys.clear();
  if (power_db.empty() || k == 0) return;
  // Weights relative to the strongest, so that 10^(p / 10) cannot overflow; the sample's law
  // depends only on the weights' ratios.
  const double top = *std::max_element(power_db.begin(), power_db.end());
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (std::size_t i = 0; i < power_db.size(); ++i) {
    const double weight = std::pow(10.0, (power_db[i] - top) / 10.0);
    // 1 - u lies in (0, 1], so the log is finite; a weight that underflows to 0 is never drawn
    // before any positive one.
    const double u = 1.0 - uniform(rng);
    const double key = weight > 0.0 ? std::log(u) / weight : -HUGE_VAL;
    keys.emplace_back(key, i);
  }
  const std::size_t n = std::min(k, keys.size());
  // Ties between keys are broken by index, so the sample depends only on the random stream.
  std::partial_sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(n), keys.end(),
                    [](const auto& a, const auto& b) {
                      return a.first != b.first ? a.first > b.first : a.second < b.second;
                    });
  for (std::size_t i = 0; i < n; ++i) chosen.push_back(keys[i].second);
  std::sort(chosen.begin(), chosen.end());
}

}  // namespace lrodom::sim
