#pragma once
// The CAN side of a run: the radar's target lists and the IMU's output groups, each paced by its
// sensor's own clock, queued on their nodes and sent through one arbitrated 1 Mbit/s bus
// (CanBusArbiter), written as a candump log; and the radar labels, one line per cycle and one per
// target:
//
//   labels/radar_cycles.csv  cycle, measurement_ns, targets, surface, on_moving, ghosts, clutter,
//                            radar_vx, radar_vy, radar_vz  (true radar velocity, radar frame)
//   labels/radar_targets.csv cycle, target, kind, moving, primitive_id, x, y, z, range_m,
//                            azimuth_rad, elevation_rad, radial_speed_mps  (noise-free truth)
//
// `cycle` is the header's cycle count and `target` the index in the list as sent, so a decoded
// RadarScan's points match their labels one to one.

#include <cstdint>
#include <string>

#include "core/common/time.hpp"
#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::sim {

struct CanPassSummary {
  std::uint64_t frames = 0;
  std::uint64_t imu_samples = 0;
  std::uint64_t radar_cycles = 0;
  std::uint64_t radar_targets = 0;
  std::uint64_t radar_ghosts = 0;   // of the targets
  std::uint64_t radar_clutter = 0;  // of the targets
  double bus_load = 0.0;            // share of the run's bus time spent on frames
  core::TimeNs max_wait_ns = 0;     // longest a frame waited for the bus
};

// Throws std::runtime_error when a file cannot be written.
CanPassSummary write_can_log(const Scenario& scenario, const std::string& can_log_path,
                             const std::string& labels_dir);

}  // namespace lrodom::sim
