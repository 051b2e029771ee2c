#pragma once
// `lrodom-inspect candump`: what a candump log holds, per bus, decoded with the project's CAN
// drivers (the same dispatcher the CAN driver thread uses).

#include <cstdio>
#include <string>
#include <vector>

#include "drivers/smartmicro/target_list_decoder.hpp"

namespace lrodom::tools {

struct CandumpInspectOptions {
  std::string path;
  // Interfaces to report, each its own bus; empty: every interface the log names.
  std::vector<std::string> interfaces;
  bool radar = true;
  std::uint32_t radar_base_id = 0x400;
  drivers::smartmicro::TargetLayout radar_layout = drivers::smartmicro::TargetLayout::kV5;
  bool imu = true;
  std::string radar_csv_path;  // one row per target
  std::string imu_csv_path;    // one row per sample
};

// Prints the report to `out`; returns the process exit code (0 ok, 1 unreadable log).
int inspect_candump(const CandumpInspectOptions& options, std::FILE* out);

}  // namespace lrodom::tools
