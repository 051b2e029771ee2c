#pragma once
// `lrodom-bench selector`: the radar preprocessing and the input selector over a simulated run's
// captures, decoded by the project's drivers, run as the daemon runs them (the whole
// OdometryPipeline: its radar-cycle history, the ego-velocity with the filter's prior, the motion
// it gives the selector), and graded against the simulator's labels.
//
// Per radar cycle a scan used: the ego-velocity estimate against the true radar velocity
// (labels/radar_cycles.csv, by the header's cycle count).
// Per LiDAR scan, with the newest radar cycle measured before the scan's end (and the earlier
// cycles of the selector's dynamic memory):
// - degeneracy: the selector's mode (kRadar, the whole LiDAR scan left out, counts as "LiDAR
//   degraded") against the scan's `degraded` label; in sector mode also each radar sector's flag
//   against the scan's radar_sector label (affected fraction above 30 %, the scan rule's
//   threshold), a hybrid scan being graded there;
// - dynamic removal, on the scans the selector gave to the LiDAR alone (kLidar): a point is
//   dynamic when it lies in a moving object's box at its own firing time (the scenario's
//   objects, grown by 5 cm for the decoded points' own error). Recall is the share of the dynamic
//   points inside the radar's field of view that were removed: the radar cannot report what it
//   does not see, and the LiDAR sees all round (the share over all dynamic points is printed
//   too). The static points removed, of all static points, are the wrongly removed share;
// - time: the ego-velocity estimates made since the previous scan plus the selection (the
//   pipeline's StageTimes), on one thread.
// Scans are matched to their labels by time (a label's span holding the scan's middle); partial
// scans, deleted ones and those without a radar cycle before them are left out.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "core/fusion/selector_config.hpp"
#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::bench {

struct SelectorBenchOptions {
  std::string scenario = "smoke";
  std::optional<std::uint64_t> seed;
  core::SelectorMode mode = core::SelectorMode::kScan;
  bool no_cache = false;
};

struct Counts {
  std::size_t true_positive = 0;
  std::size_t false_positive = 0;
  std::size_t false_negative = 0;
  std::size_t true_negative = 0;
  // NaN when undefined (no positives in the truth, or none predicted).
  double recall() const noexcept;
  double precision() const noexcept;
};

struct SelectorFigures {
  std::string scenario;
  std::uint64_t seed = 0;
  bool reused_run = false;
  std::size_t scans = 0;  // LiDAR scans evaluated
  std::size_t scans_lidar = 0, scans_radar = 0, scans_hybrid = 0;
  std::size_t radar_cycles = 0, ego_valid = 0;  // the cycles the scans used
  double ego_velocity_rmse = 0.0;  // m/s, over the valid estimates, 3-D
  Counts degeneracy;
  Counts sectors;                                       // sector mode only
  std::size_t dynamic_points = 0, dynamic_removed = 0;  // in the radar's field of view
  std::size_t dynamic_points_all = 0, dynamic_removed_all = 0;
  std::size_t static_points = 0, static_removed = 0;
  double dynamic_recall = 0.0;  // in the radar's field of view
  double dynamic_recall_all = 0.0;
  double static_wrongly_removed = 0.0;
  double median_ms_per_scan = 0.0;
  double p99_ms_per_scan = 0.0;
};

// Simulates the scenario (or reuses the cached run) and evaluates it. Throws on a bad scenario or
// unreadable files.
SelectorFigures run_selector_bench(const SelectorBenchOptions& options);

// Evaluates the run of `scenario` written into `run_dir` (by sim::run_scenario) with a selector
// of this configuration.
SelectorFigures evaluate_selector(const sim::Scenario& scenario, const std::string& run_dir,
                                  const core::SelectorConfig& config);

void print_text(const SelectorFigures& f, core::SelectorMode mode);
void print_json(const SelectorFigures& f, core::SelectorMode mode);

}  // namespace lrodom::bench
