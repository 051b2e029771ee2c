#pragma once
// Velodyne azimuths are integers in 0.01 deg (centidegrees), 0..35999.

namespace lrodom::drivers::velodyne {

inline constexpr int kCdegPerTurn = 36000;
inline constexpr int kHalfTurnCdeg = kCdegPerTurn / 2;

// Brings an azimuth that is at most one turn off back into 0..35999 without a division.
constexpr int wrap_once(int cdeg) {
  if (cdeg < 0) return cdeg + kCdegPerTurn;
  if (cdeg >= kCdegPerTurn) return cdeg - kCdegPerTurn;
  return cdeg;
}

}  // namespace lrodom::drivers::velodyne
