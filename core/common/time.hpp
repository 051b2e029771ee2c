#pragma once
// Time in lrodom: signed 64-bit nanoseconds on one host time base (CLOCK_REALTIME epoch).
// Signed so that differences and "before the epoch" offsets need no special cases; 64 bits
// last until the year 2262.

#include <cstdint>
#include <ctime>

namespace lrodom::core {

using TimeNs = std::int64_t;

inline constexpr TimeNs kNsPerUs = 1'000;
inline constexpr TimeNs kNsPerMs = 1'000'000;
inline constexpr TimeNs kNsPerSec = 1'000'000'000;
inline constexpr TimeNs kNsPerHour = 3'600 * kNsPerSec;

constexpr double to_seconds(TimeNs t) { return static_cast<double>(t) * 1e-9; }

constexpr TimeNs from_timespec(const std::timespec& t) {
  return static_cast<TimeNs>(t.tv_sec) * kNsPerSec + t.tv_nsec;
}

}  // namespace lrodom::core
