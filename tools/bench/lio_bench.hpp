#pragma once
// `lrodom-bench lio`: drivers, selector and odometry over a run's captures in one thread,
// deterministically and as fast as it goes, with per-scan timing, allocations per scan, the
// selector's mode counts and the odometry's statuses; on a simulated run also the trajectory
// graded against the ground truth with lrodom-eval's code (APE after SE(3) alignment).
//
// The estimate's times are the scans' ends on the LiDAR's clock, mapped to true time with the
// scenario's LiDAR clock model (as the selector bench maps them to the labels), so that they
// meet the ground truth's clock; the ground truth is interpolated to them.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/pipeline/odometry_pipeline.hpp"
#include "tools/eval/evaluate.hpp"
#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::bench {

struct LioBenchOptions {
  std::string scenario = "carpark";
  std::optional<std::uint64_t> seed;
  core::OdometryMethod method = core::OdometryMethod::kFusion;
  bool no_cache = false;
  std::string tum_out;    // write the estimate here when not empty
  std::string scans_csv;  // write one row per scan here when not empty (scan_log.hpp)
  // false: the radar's velocity is not a measurement (the paper's use of the radar: its static
  // points only).
  bool radar_velocity = true;
};

// A recorded run instead of a scenario: its lrodomd.yaml (the sensors, and the odometry's
// settings when it has an `odometry:` section), its captures, and optionally a ground truth in
// TUM format on the captures' clock.
struct LioCaptureOptions {
  std::string config;
  std::string pcap;
  std::string candump;
  std::string groundtruth;  // empty: no evaluation
  std::optional<core::OdometryMethod> method;  // overrides the config's odometry.method
  std::string tum_out;
  std::string scans_csv;
  bool radar_velocity = true;  // false overrides the config's odometry.lio.use_radar_velocity
};

// Allocations counted by the caller's operator new (the bench binary replaces it); null: not
// counted.
using AllocationCounter = std::function<std::uint64_t()>;

struct LioFigures {
  std::string scenario;
  std::uint64_t seed = 0;
  core::OdometryMethod method = core::OdometryMethod::kFusion;
  bool reused_run = false;
  std::size_t scans = 0;
  std::size_t scans_lidar = 0, scans_radar = 0, scans_hybrid = 0;
  std::size_t scans_initializing = 0, scans_few_points = 0, scans_rejected = 0,
              scans_degenerate = 0;
  double median_ms_per_scan = 0.0;
  double p99_ms_per_scan = 0.0;
  double max_ms_per_scan = 0.0;
  double allocations_per_scan = -1.0;  // after the first 10 scans; -1: not counted
  std::size_t map_points = 0;
  // Resident memory of the process (VmRSS) once the warm-up scans are done, and at the end of
  // the run: the odometry's memory is flat when they agree. 0: unknown.
  double rss_after_warmup_mib = 0.0;
  double rss_at_end_mib = 0.0;
  std::optional<eval::EvalFigures> eval;  // when the ground truth is known
};

// Simulates the scenario (or reuses the cached run) and evaluates the odometry on it.
LioFigures run_lio_bench(const LioBenchOptions& options, const AllocationCounter& allocations);

// Runs the odometry over recorded captures; the estimate's times are the scans' ends as the
// drivers stamp them.
LioFigures run_lio_on_captures(const LioCaptureOptions& options,
                               const AllocationCounter& allocations);

// Runs the odometry over the run in run_dir (written by sim::run_scenario for `scenario`).
// tum_out, scans_csv: where to write the estimate and the per-scan log, or empty.
LioFigures evaluate_lio(const sim::Scenario& scenario, const std::string& run_dir,
                        const core::PipelineConfig& config, const std::string& tum_out,
                        const AllocationCounter& allocations, const std::string& scans_csv = "");

const char* method_name(core::OdometryMethod method);
void print_text(const LioFigures& f);
void print_json(const LioFigures& f);

}  // namespace lrodom::bench
