#include "tools/eval/error_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace lrodom::eval {

ErrorStatistics error_statistics(std::vector<double> errors) {
  ErrorStatistics stats;
  stats.count = errors.size();
  if (errors.empty()) return stats;
  double sum = 0.0;
  double sum_of_squares = 0.0;
  for (const double e : errors) {
    sum += e;
    sum_of_squares += e * e;
  }
  const auto n = static_cast<double>(errors.size());
  stats.rmse = std::sqrt(sum_of_squares / n);
  stats.mean = sum / n;
  stats.max = *std::max_element(errors.begin(), errors.end());
  const auto middle = errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2);
  std::nth_element(errors.begin(), middle, errors.end());
  stats.median = *middle;
  if (errors.size() % 2 == 0) {
    // The other middle value is the largest of the lower half nth_element left before `middle`.
    stats.median = 0.5 * (stats.median + *std::max_element(errors.begin(), middle));
  }
  return stats;
}

}  // namespace lrodom::eval
