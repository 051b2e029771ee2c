#pragma once
// One radar measurement cycle: a fixed-capacity target list, trivially copyable so it can be
// copied into and out of ring slots without allocation.

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/common/time.hpp"

namespace lrodom::core {

// One radar target in the radar frame (x forward, y left, z up).
struct RadarPoint {
  float x;
  float y;
  float z;
  float range_m;
  float azimuth_rad;       // positive to the left
  float elevation_rad;     // positive up
  float radial_speed_mps;  // negative when the target approaches
  float rcs_dbsm;
  float snr_db;            // power minus noise
};

struct RadarScan {
  static constexpr std::size_t kCapacity = 256;

  TimeNs time_ns = 0;             // measurement time on the host base (receive minus latency)
  std::uint32_t cycle_count = 0;  // the sensor's own cycle counter
  float cycle_duration_s = 0;
  std::uint16_t announced_targets = 0;  // as the header said
  std::uint16_t count = 0;              // points stored
  std::array<RadarPoint, kCapacity> points{};
};

}  // namespace lrodom::core
