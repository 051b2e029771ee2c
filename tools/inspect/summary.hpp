#pragma once
// Small statistics and formatting helpers for the inspect reports.

#include <cstdint>
#include <string>
#include <vector>

#include "core/common/time.hpp"

namespace lrodom::tools {

// Minimum, median and maximum of a sample (all 0 for an empty one).
struct Spread {
  double min = 0;
  double median = 0;
  double max = 0;
};
Spread spread_of(std::vector<double> values);

// "2014-11-10T18:36:57.383637000Z".
std::string format_utc(core::TimeNs t);

}  // namespace lrodom::tools
