#pragma once
// The LiDAR side of a run: every VLP-16 data packet of the run and a position packet per second
// of the sensor's clock, written to a pcap as the recording computer captures them, and the
// per-scan labels (scan_labels.hpp).
//
// Capture time = send time + latency + |N(0, jitter)|, the half-normal standing for interrupt
// and scheduling delay; packets keep their send order, and each starts no earlier than the
// previous one's end on the 100 Mbit/s link, as on the wire. Packets in a deletion window are
// simulated (the labels still count their rays) but left out of the capture. The run holds the
// packets whose first firing comes before its end, so the last one fires up to 1.3 ms past it.

#include <cstdint>
#include <string>

#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::sim {

struct LidarPassSummary {
  std::uint64_t data_packets = 0;      // written
  std::uint64_t deleted_packets = 0;   // simulated, left out by a deletion window
  std::uint64_t position_packets = 0;  // written
  std::uint64_t rays = 0;
  std::uint64_t scans = 0;
  std::uint64_t degraded_scans = 0;
  LidarSimStats sim;
};

// Throws std::runtime_error when a file cannot be written.
LidarPassSummary write_lidar_capture(const Scenario& scenario, const std::string& pcap_path,
                                     const std::string& labels_dir);

}  // namespace lrodom::sim
