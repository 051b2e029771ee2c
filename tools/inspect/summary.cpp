#include "tools/inspect/summary.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>

namespace lrodom::tools {

Spread spread_of(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double median = n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return {values.front(), median, values.back()};
}

std::string format_utc(core::TimeNs t) {
  core::TimeNs secs = t / core::kNsPerSec;
  core::TimeNs frac = t % core::kNsPerSec;
  if (frac < 0) {
    frac += core::kNsPerSec;
    --secs;
  }
  const auto tt = static_cast<std::time_t>(secs);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%09lldZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<long long>(frac));
  return buf;
}

}  // namespace lrodom::tools
