#pragma once
// Which of the cycle's detectable scatterers the sensor reports.
//
// A real sensor lists the strongest peaks of its range-Doppler-angle spectrum; which of several
// similar peaks make the list changes from cycle to cycle. The model draws without replacement
// with probability in proportion to received power, RCS / r^4 (the radar equation), using
// Efraimidis and Spirakis' keys log(u) / w: the k largest keys are a weighted sample of size k.
// Strong, near surfaces then dominate the list, and weak, far ones appear now and then.

#include <cstddef>
#include <random>
#include <span>
#include <utility>
#include <vector>

namespace lrodom::sim {

// power_at_1m_db + rcs_dbsm - 40 log10(range_m / 1 m).
double received_power_db(double rcs_dbsm, double range_m, double power_at_1m_db) noexcept;

// Picks min(k, power_db.size()) indices into power_db, weighted by 10^(power_db / 10), and writes
// them to `chosen` in increasing order. `keys` is scratch; with capacity for power_db.size()
// entries reserved beforehand nothing allocates.
void select_weighted(std::span<const double> power_db, std::size_t k, std::mt19937_64& rng,
                     std::vector<std::pair<double, std::size_t>>& keys,
                     std::vector<std::size_t>& chosen);

}  // namespace lrodom::sim
