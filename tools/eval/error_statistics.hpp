#pragma once
// The summary figures of a list of errors.

#include <cstddef>
#include <limits>
#include <vector>

namespace lrodom::eval {

struct ErrorStatistics {
  static constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();
  std::size_t count = 0;
  // NaN when count is 0. The median of an even count is the mean of the middle two.
  double rmse = kUndefined;
  double mean = kUndefined;
  double median = kUndefined;
  double max = kUndefined;
};

ErrorStatistics error_statistics(std::vector<double> errors);

}  // namespace lrodom::eval
