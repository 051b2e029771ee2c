#include "tools/bench/lio_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "daemon/config/lrodomd_config.hpp"
#include "tools/bench/bench_report.hpp"
#include "tools/bench/scan_log.hpp"
#include "daemon/runtime/single_thread_replay.hpp"
#include "tools/bench/sensor_setup.hpp"
#include "tools/bench/sim_cache.hpp"
#include "tools/eval/tum_trajectory.hpp"

namespace lrodom::bench {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
// Scans before this are warm-up for the allocation count (buffers the map grows into are
// allocated up front, but the first scans initialise and build the map).
constexpr std::size_t kWarmupScans = 10;

// VmRSS from /proc/self/status, in MiB; 0 when it cannot be read.
double resident_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
  }
  return 0.0;
}

}  // namespace

const char* method_name(core::OdometryMethod method) {
  return core::name_of<core::OdometryMethod>(core::kOdometryMethodNames, method).data();
}

LioFigures run_lio_bench(const LioBenchOptions& options, const AllocationCounter& allocations) {
  const SimulatedRun run = simulate_or_reuse(options.scenario, options.seed, options.no_cache);
  core::PipelineConfig config;
  config.method = options.method;
  config.lio.use_radar_velocity = options.radar_velocity;
  LioFigures f =
      evaluate_lio(*run.scenario, run.dir, config, options.tum_out, allocations, options.scans_csv);
  f.reused_run = run.reused;
  return f;
}

namespace {

// The replay loop both entry points share: every scan through the pipeline, the figures
// gathered, the estimate's poses stamped by `output_time` (the scan's end in, the estimate's
// time out).
template <typename OutputTime>
LioFigures replay_lio(const SensorSetup& setup, const std::string& pcap, const std::string& candump,
                      const core::PipelineConfig& config, OutputTime output_time,
                      const AllocationCounter& allocations, eval::Trajectory& estimate,
                      ScanLog& log) {
  LioFigures f;
  f.method = config.method;
  daemon::SingleThreadReplay replay(pcap, candump, setup.drivers);
  const auto pipeline = std::make_unique<core::OdometryPipeline>(config, setup.body_from_lidar,
                                                                 setup.body_from_radar);
  std::vector<double> times_ms;
  std::uint64_t counted_allocations = 0;
  std::size_t counted_scans = 0;

  // IMU samples and radar cycles go to the pipeline as the log is read; add_lidar, timed, feeds
  // them to the filter up to the scan's end. A radar cycle's ego-velocity is estimated when the
  // filter reaches its time, in add_imu or in add_lidar (then inside the timing: about 12 us per
  // cycle, two cycles per scan; StageTimes::radar_ns). Allocations are counted in every
  // call into the pipeline (not in the replay's own reading) once the warm-up scans are done.
  const auto counted = [&](auto&& call) {
    const bool counting = allocations && f.scans >= kWarmupScans;
    const std::uint64_t before = counting ? allocations() : 0;
    call();
    if (counting) counted_allocations += allocations() - before;
  };
  replay.on_radar([&](const core::RadarScan& r) { counted([&] { pipeline->add_radar(r); }); });
  replay.on_imu([&](const core::ImuSample& imu) { counted([&] { pipeline->add_imu(imu); }); });
  while (const core::LidarScan* scan = replay.next()) {
    if (scan->partial) continue;
    const core::LioOutput* result = nullptr;
    double ms = 0.0;
    counted([&] {
      const auto start = std::chrono::steady_clock::now();
      result = &pipeline->add_lidar(*scan);
      ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
               .count();
    });
    const core::LioOutput& out = *result;
    if (allocations && f.scans >= kWarmupScans) ++counted_scans;
    if (f.scans == kWarmupScans) f.rss_after_warmup_mib = resident_mib();
    ++f.scans;
    f.scans_lidar += out.mode == core::FusionMode::kLidar;
    f.scans_radar += out.mode == core::FusionMode::kRadar;
    f.scans_hybrid += out.mode == core::FusionMode::kHybrid;
    f.scans_initializing += (out.status & core::kLioInitializing) != 0;
    f.scans_few_points += (out.status & core::kLioFewPoints) != 0;
    f.scans_rejected += (out.status & core::kLioUpdateRejected) != 0;
    f.scans_degenerate += (out.status & core::kLioDegenerate) != 0;
    log.write(output_time(out.time_ns), out);
    if (!out.valid) continue;
    times_ms.push_back(ms);
    estimate.push_back({output_time(out.time_ns), out.position, out.orientation});
  }
  f.rss_at_end_mib = resident_mib();
  f.median_ms_per_scan = quantile(times_ms, 0.5);
  f.p99_ms_per_scan = quantile(times_ms, 0.99);
  f.max_ms_per_scan = times_ms.empty() ? kNan : *std::max_element(times_ms.begin(), times_ms.end());
  if (allocations && counted_scans > 0) {
    f.allocations_per_scan =
        static_cast<double>(counted_allocations) / static_cast<double>(counted_scans);
  }
  f.map_points = pipeline->filter().map().point_count();
  return f;
}

void write_estimate(const std::string& path, const eval::Trajectory& estimate) {
  if (path.empty()) return;
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot be written");
  eval::write_tum(out, estimate);
}

// APE after SE(3) alignment, the ground truth interpolated to the estimate's times.
std::optional<eval::EvalFigures> grade(const std::string& truth_path,
                                       const eval::Trajectory& estimate) {
  if (estimate.size() < eval::kMinPosesToAlign) return std::nullopt;
  eval::EvalOptions options;
  options.association.interpolate = true;
  return eval::evaluate(eval::read_tum_file(truth_path), estimate, options);
}

}  // namespace

LioFigures evaluate_lio(const sim::Scenario& s, const std::string& dir,
                        const core::PipelineConfig& config, const std::string& tum_out,
                        const AllocationCounter& allocations, const std::string& scans_csv) {
  const SensorSetup setup = sensor_setup_of_run(dir);
  eval::Trajectory estimate;
  ScanLog log(scans_csv);
  LioFigures f = replay_lio(
      setup, dir + "/lidar.pcap", dir + "/can.log", config,
      // The scans are on the host base (a free-running clock mapped), which in a simulated run
      // is the true time base.
      [](core::TimeNs t) { return t; }, allocations, estimate, log);
  f.scenario = s.name;
  f.seed = s.seed;
  write_estimate(tum_out, estimate);
  f.eval = grade(dir + "/groundtruth.tum", estimate);
  return f;
}

LioFigures run_lio_on_captures(const LioCaptureOptions& options,
                               const AllocationCounter& allocations) {
  const daemon::LrodomdConfig loaded = daemon::load_config(options.config);
  const SensorSetup setup = sensor_setup_of(loaded.sensors);
  core::PipelineConfig config = loaded.odometry;
  if (options.method) config.method = *options.method;
  if (!options.radar_velocity) config.lio.use_radar_velocity = false;
  eval::Trajectory estimate;
  ScanLog log(options.scans_csv);
  LioFigures f = replay_lio(
      setup, options.pcap, options.candump, config, [](core::TimeNs t) { return t; }, allocations,
      estimate, log);
  f.scenario = options.pcap;
  write_estimate(options.tum_out, estimate);
  if (!options.groundtruth.empty()) f.eval = grade(options.groundtruth, estimate);
  return f;
}

void print_text(const LioFigures& f) {
  std::printf(
      "lio on %s (seed %llu, %s run), method %s: %zu scans (%zu LiDAR, %zu radar, %zu hybrid)\n",
      f.scenario.c_str(), static_cast<unsigned long long>(f.seed),
      f.reused_run ? "cached" : "fresh", method_name(f.method), f.scans, f.scans_lidar,
      f.scans_radar, f.scans_hybrid);
  std::printf(
      "status: %zu initialising, %zu with too few points, %zu updates rejected, %zu degenerate; "
      "map %zu points\n",
      f.scans_initializing, f.scans_few_points, f.scans_rejected, f.scans_degenerate, f.map_points);
  std::printf("time per scan (one thread): median %.3f ms, p99 %.3f ms, max %.3f ms\n",
              f.median_ms_per_scan, f.p99_ms_per_scan, f.max_ms_per_scan);
  if (f.allocations_per_scan >= 0.0) {
    std::printf("allocations per scan after %zu scans: %.3f\n", kWarmupScans,
                f.allocations_per_scan);
  }
  std::printf("resident memory: %.1f MiB after %zu scans, %.1f MiB at the end\n",
              f.rss_after_warmup_mib, kWarmupScans, f.rss_at_end_mib);
  if (f.eval) {
    const eval::EvalFigures& e = *f.eval;
    std::printf(
        "trajectory (SE(3)-aligned, %zu poses, %.1f m): APE RMSE %.3f m (max %.3f m), RPE %.3f m "
        "per frame, %.3f m per %.0f m, drift %.2f %%\n",
        e.matched_poses, e.distance_m, e.ape_translation_m.rmse, e.ape_translation_m.max,
        e.rpe_1frame_translation_m.rmse, e.rpe_segment_translation_m.rmse, e.options.segment_m,
        e.drift_percent);
  }
}

void print_json(const LioFigures& f) {
  const double nan = kNan;
  const eval::EvalFigures* e = f.eval ? &*f.eval : nullptr;
  std::printf(
      "{\"scenario\": \"%s\", \"seed\": %llu, \"method\": \"%s\", \"scans\": %zu, "
      "\"scans_lidar\": %zu, \"scans_radar\": %zu, \"scans_hybrid\": %zu, "
      "\"scans_few_points\": %zu, \"scans_rejected\": %zu, \"scans_degenerate\": %zu, "
      "\"median_ms_per_scan\": %s, \"p99_ms_per_scan\": %s, \"allocations_per_scan\": %s, "
      "\"ape_rmse\": %s, \"ape_max\": %s, \"rpe_rmse_1frame\": %s, \"rpe_rmse_10m\": %s, "
      "\"drift_percent\": %s, \"matched_poses\": %zu, \"rss_after_warmup_mib\": %s, "
      "\"rss_at_end_mib\": %s}\n",
      f.scenario.c_str(), static_cast<unsigned long long>(f.seed), method_name(f.method), f.scans,
      f.scans_lidar, f.scans_radar, f.scans_hybrid, f.scans_few_points, f.scans_rejected,
      f.scans_degenerate, json_number(f.median_ms_per_scan).c_str(),
      json_number(f.p99_ms_per_scan).c_str(),
      json_number(f.allocations_per_scan >= 0.0 ? f.allocations_per_scan : nan).c_str(),
      json_number(e ? e->ape_translation_m.rmse : nan).c_str(),
      json_number(e ? e->ape_translation_m.max : nan).c_str(),
      json_number(e ? e->rpe_1frame_translation_m.rmse : nan).c_str(),
      json_number(e ? e->rpe_segment_translation_m.rmse : nan).c_str(),
      json_number(e ? e->drift_percent : nan).c_str(), e ? e->matched_poses : std::size_t{0},
      json_number(f.rss_after_warmup_mib).c_str(), json_number(f.rss_at_end_mib).c_str());
}

}  // namespace lrodom::bench
