#pragma once
// Runs a scenario and writes everything a recording of it would hold, plus its truth, into one
// directory:
//
//   lidar.pcap        VLP-16 data and position packets as captured (lidar_capture_pass.hpp)
//   can.log           radar and IMU frames on one bus, candump -l format (can_log_pass.hpp)
//   groundtruth.tum   the body pose (truth_pass.hpp)
//   labels/           lidar_scans.csv, radar_cycles.csv, radar_targets.csv, objects.csv
//   lrodomd.yaml      the daemon's sensor section for this run (sensor_config_writer.hpp)
//   scenario.yaml     the fully resolved scenario, seed included
//
// The three passes are independent (each has its own random streams and reads the scenario
// only), so the LiDAR pass, by far the largest, runs on a thread of its own beside the CAN and
// truth passes. Every file streams: memory does not grow with the run's duration. Same scenario
// and seed give byte-identical files.

#include <string>

#include "tools/sim/runner/can_log_pass.hpp"
#include "tools/sim/runner/lidar_capture_pass.hpp"
#include "tools/sim/runner/truth_pass.hpp"
#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::sim {

// What a run's files look like for a given scenario text; a cache of runs keys on it with the
// text. Raise it whenever the simulator writes different files for the same scenario.
// 2: lrodomd.yaml's extrinsics with every digit (were rounded to 9 decimals).
inline constexpr int kRunFormat = 2;

struct RunSummary {
  LidarPassSummary lidar;
  CanPassSummary can;
  TruthPassSummary truth;
};

// Creates `out_dir` (and labels/) when missing. Throws std::runtime_error naming the file when
// something cannot be written.
RunSummary run_scenario(const Scenario& scenario, const std::string& out_dir);

}  // namespace lrodom::sim
