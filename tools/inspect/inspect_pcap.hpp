#pragma once
// `lrodom-inspect pcap`: what a Velodyne capture holds, decoded with the project's drivers.

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "core/common/lidar_model.hpp"

namespace lrodom::tools {

struct PcapInspectOptions {
  std::string path;
  std::uint16_t data_port = 2368;
  std::uint16_t position_port = 8308;
  std::optional<core::LidarModel> model;  // overrides the packets' product id
  double cut_azimuth_deg = 0.0;
  std::string csv_path;  // one row per point when set
};

// Prints the report to `out`; returns the process exit code (0 ok, 1 unreadable capture).
int inspect_pcap(const PcapInspectOptions& options, std::FILE* out);

}  // namespace lrodom::tools
