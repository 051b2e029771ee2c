#pragma once
// Physical value to a fixed-point wire field: divide by the field's step, round to the nearest
// count (halves away from zero), saturate to the field's range. Saturating rather than wrapping
// keeps an out-of-range value at the nearest value the field can carry, as a sensor clips. NaN
// gives 0 counts: it has no nearest value, and 0 keeps the frame well formed.

#include <cmath>
#include <cstdint>

namespace lrodom::sim {

// round(value / step) + offset, saturated to [min_count, max_count].
inline std::int64_t quantize(double value, double step, std::int64_t offset, std::int64_t min_count,
                             std::int64_t max_count) noexcept {
  const double counts = std::round(value / step) + static_cast<double>(offset);
  if (std::isnan(counts)) return 0;
  if (counts <= static_cast<double>(min_count)) return min_count;
  if (counts >= static_cast<double>(max_count)) return max_count;
  return static_cast<std::int64_t>(counts);
}

// An unsigned field of `bits` bits.
inline std::uint64_t quantize_unsigned(double value, double step, std::int64_t offset,
                                       unsigned bits) noexcept {
  const auto max_count = static_cast<std::int64_t>((std::uint64_t{1} << bits) - 1);
  return static_cast<std::uint64_t>(quantize(value, step, offset, 0, max_count));
}

inline std::int16_t quantize_int16(double value, double step) noexcept {
  return static_cast<std::int16_t>(quantize(value, step, 0, INT16_MIN, INT16_MAX));
}

}  // namespace lrodom::sim
