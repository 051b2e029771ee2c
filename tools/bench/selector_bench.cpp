#include "tools/bench/selector_bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/pipeline/odometry_pipeline.hpp"
#include "tools/bench/bench_report.hpp"
#include "daemon/runtime/single_thread_replay.hpp"
#include "tools/bench/sensor_setup.hpp"
#include "tools/bench/sim_cache.hpp"
#include "tools/sim/labels/csv_table.hpp"

namespace lrodom::bench {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
// The scan rule's threshold, applied to a sector's affected fraction.
constexpr double kDegradedFraction = 0.30;
// Decoded points sit within millimetres of their surface; the objects' boxes are grown by this
// to hold them, and the clock mapping's few milliseconds of a walking pace.
constexpr float kBoxMargin = 0.05f;

void count(Counts& c, bool truth, bool predicted) {
  if (truth && predicted) ++c.true_positive;
  if (!truth && predicted) ++c.false_positive;
  if (truth && !predicted) ++c.false_negative;
  if (!truth && !predicted) ++c.true_negative;
}

// Where the LiDAR is at any instant of one scan: the exact poses at its first and last firing,
// interpolated between (the scan lasts 0.1 s; the vehicle's acceleration leaves micrometres).
class ScanPoses {
 public:
  ScanPoses(const sim::Scenario& s, core::TimeNs t0, core::TimeNs t1) : t0_(t0), t1_(t1) {
    const auto pose = [&](core::TimeNs t) {
      const sim::BodyState b = s.trajectory.state(t);
      Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
      world_from_body.linear() = b.orientation.toRotationMatrix();
      world_from_body.translation() = b.position;
      return world_from_body * s.lidar.body_from_lidar;
    };
    p0_ = pose(t0);
    p1_ = pose(t1);
    q0_ = Eigen::Quaterniond(p0_.linear());
    q1_ = Eigen::Quaterniond(p1_.linear());
  }
  Eigen::Vector3d to_world(const Eigen::Vector3d& p, core::TimeNs t) const {
    const double a = t1_ > t0_ ? static_cast<double>(t - t0_) / static_cast<double>(t1_ - t0_) : 0;
    return q0_.slerp(a, q1_) * p + (1.0 - a) * p0_.translation() + a * p1_.translation();
  }

 private:
  core::TimeNs t0_, t1_;
  Eigen::Isometry3d p0_, p1_;
  Eigen::Quaterniond q0_, q1_;
};

// Which points of a scan lie in a moving object's box at their own time. Objects whose path
// over the scan stays far from a point are skipped by a bounding sphere, so the exact (slow)
// object states are evaluated only near them.
class DynamicTruth {
 public:
  DynamicTruth(const sim::MovingObjects& objects, core::TimeNs t0, core::TimeNs t1)
      : objects_(objects) {
    for (const sim::MovingObject& o : objects.objects()) {
      const sim::ObjectState a = o.state(t0), b = o.state(t1);
      const Eigen::Vector3f centre = 0.5f * (a.box.center + b.box.center);
      const float radius = a.box.half_size.norm() + 0.5f * (a.box.center - b.box.center).norm();
      spheres_.push_back({centre, radius + kBoxMargin});
    }
  }
  bool dynamic(const Eigen::Vector3f& world_point, core::TimeNs t) const {
    for (std::size_t i = 0; i < spheres_.size(); ++i) {
      if ((world_point - spheres_[i].centre).squaredNorm() >
          spheres_[i].radius * spheres_[i].radius) {
        continue;
      }
      if (objects_.objects()[i].state(t).contains(world_point, kBoxMargin)) return true;
    }
    return false;
  }

 private:
  struct Sphere {
    Eigen::Vector3f centre;
    float radius;
  };
  const sim::MovingObjects& objects_;
  std::vector<Sphere> spheres_;
};

// Whether a LiDAR-frame point lies in the radar's field of view.
class RadarView {
 public:
  explicit RadarView(const sim::Scenario& s)
      : radar_from_lidar_(s.radar.config.radar_in_body.inverse() * s.lidar.body_from_lidar),
        config_(s.radar.config) {}
  bool sees(const Eigen::Vector3d& lidar_point) const {
    const Eigen::Vector3d p = radar_from_lidar_ * lidar_point;
    const double range = p.norm();
    return range >= config_.min_range_m && range <= config_.max_range_m &&
           std::abs(std::atan2(p.y(), p.x())) <= config_.azimuth_half_fov_rad &&
           std::abs(std::asin(p.z() / range)) <= config_.elevation_half_fov_rad;
  }

 private:
  Eigen::Isometry3d radar_from_lidar_;
  const sim::RadarConfig& config_;
};

// The label row whose span holds true time t, searching forward from `row`.
std::optional<std::size_t> label_at(const sim::CsvTable& labels, std::size_t& row, core::TimeNs t) {
  while (row < labels.size() && labels.integer(row, "last_ns") < t) ++row;
  if (row < labels.size() && labels.integer(row, "first_ns") <= t) return row;
  return std::nullopt;
}

}  // namespace

double Counts::recall() const noexcept {
  const std::size_t p = true_positive + false_negative;
  return p == 0 ? kNan : static_cast<double>(true_positive) / static_cast<double>(p);
}

double Counts::precision() const noexcept {
  const std::size_t p = true_positive + false_positive;
  return p == 0 ? kNan : static_cast<double>(true_positive) / static_cast<double>(p);
}

SelectorFigures run_selector_bench(const SelectorBenchOptions& options) {
  const SimulatedRun run = simulate_or_reuse(options.scenario, options.seed, options.no_cache);
  core::SelectorConfig config;
  config.mode = options.mode;
  SelectorFigures f = evaluate_selector(*run.scenario, run.dir, config);
  f.reused_run = run.reused;
  return f;
}

SelectorFigures evaluate_selector(const sim::Scenario& s, const std::string& dir,
                                  const core::SelectorConfig& selector_config) {
  const core::SelectorMode mode = selector_config.mode;
  SelectorFigures f;
  f.scenario = s.name;
  f.seed = s.seed;

  const sim::CsvTable scan_labels(dir + "/labels/lidar_scans.csv");
  const sim::CsvTable cycle_labels(dir + "/labels/radar_cycles.csv");
  std::vector<Eigen::Vector3d> true_velocity(cycle_labels.size());
  for (std::size_t i = 0; i < cycle_labels.size(); ++i) {
    if (cycle_labels.integer(i, "cycle") != static_cast<long long>(i)) {
      throw std::runtime_error(dir + "/labels/radar_cycles.csv: cycles not numbered 0, 1, ...");
    }
    true_velocity[i] = {cycle_labels.number(i, "radar_vx"), cycle_labels.number(i, "radar_vy"),
                        cycle_labels.number(i, "radar_vz")};
  }

  const SensorSetup setup = sensor_setup_of_run(dir);
  daemon::SingleThreadReplay replay(dir + "/lidar.pcap", dir + "/can.log", setup.drivers);
  // The daemon's pipeline, whole: its radar-cycle history, its ego-velocity (with the filter's
  // prior), the motion the selector is given; graded here on the selector's output.
  core::PipelineConfig pipeline_config;
  pipeline_config.selector = selector_config;
  const auto pipeline = std::make_unique<core::OdometryPipeline>(
      pipeline_config, setup.body_from_lidar, setup.body_from_radar);
  std::map<core::TimeNs, std::uint32_t> cycle_at;  // radar cycles by time, for their labels
  replay.on_radar([&](const core::RadarScan& r) {
    cycle_at[r.time_ns] = r.cycle_count;
    pipeline->add_radar(r);
  });
  replay.on_imu([&](const core::ImuSample& imu) { pipeline->add_imu(imu); });

  std::optional<core::TimeNs> last_graded_cycle;
  double squared_error = 0.0;
  std::vector<double> times_ms;
  std::vector<std::uint8_t> removed;
  std::size_t label_row = 0;
  const RadarView radar_view(s);

  while (const core::LidarScan* scan = replay.next()) {
    if (scan->partial) continue;
    pipeline->add_lidar(*scan);
    if (!pipeline->last_scan_had_radar()) continue;
    const core::FusionInput& out = pipeline->last_input();
    // The ego-velocity of each cycle a scan used, once.
    if (out.radar_time_ns != last_graded_cycle) {
      last_graded_cycle = out.radar_time_ns;
      ++f.radar_cycles;
      const auto cycle = cycle_at.find(out.radar_time_ns);
      if (out.ego.valid() && cycle != cycle_at.end() && cycle->second < true_velocity.size()) {
        ++f.ego_valid;
        squared_error += (out.ego.velocity - true_velocity[cycle->second]).squaredNorm();
      }
    }

    // The scans are on the host base (the LiDAR's free-running clock mapped onto it), which in a
    // simulated run is the true time base, to the mapping's error (the network's least delay).
    const core::TimeNs true_mid = scan->start_ns / 2 + scan->end_ns / 2;
    const std::optional<std::size_t> label = label_at(scan_labels, label_row, true_mid);
    if (!label || scan_labels.integer(*label, "partial") != 0 ||
        scan_labels.integer(*label, "deleted_rays") != 0) {
      continue;
    }
    const core::StageTimes& stages = pipeline->last_times();
    times_ms.push_back(1e-6 * static_cast<double>(stages.radar_ns + stages.select_ns));
    ++f.scans;

    const bool degraded_truth = scan_labels.integer(*label, "degraded") != 0;
    // The scan's decision: the whole LiDAR scan left out. A hybrid scan (sector mode) keeps its
    // clear sectors and is graded per sector below.
    count(f.degeneracy, degraded_truth, out.mode == core::FusionMode::kRadar);
    f.scans_lidar += out.mode == core::FusionMode::kLidar;
    f.scans_radar += out.mode == core::FusionMode::kRadar;
    f.scans_hybrid += out.mode == core::FusionMode::kHybrid;
    if (mode == core::SelectorMode::kSector) {
      for (std::uint8_t i = 0; i < out.stats.degeneracy.sector_count; ++i) {
        const double affected = scan_labels.number(*label, "radar_sector" + std::to_string(i));
        count(f.sectors, affected > kDegradedFraction,
              out.mode == core::FusionMode::kRadar || out.stats.degeneracy.sectors[i].degraded);
      }
    }

    if (out.mode != core::FusionMode::kLidar) continue;
    const auto points = scan->points();
    removed.assign(points.size(), 0);
    for (const std::uint32_t i : out.removed()) removed[i] = 1;
    const core::TimeNs t0 = scan->start_ns;
    const core::TimeNs t1 = scan->end_ns;
    const ScanPoses poses(s, t0, t1);
    const DynamicTruth truth(s.objects, t0, t1);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const core::TimeNs t = scan->point_time(i);
      const Eigen::Vector3d p(points[i].x, points[i].y, points[i].z);
      if (truth.dynamic(poses.to_world(p, t).cast<float>(), t)) {
        ++f.dynamic_points_all;
        f.dynamic_removed_all += removed[i];
        if (radar_view.sees(p)) {
          ++f.dynamic_points;
          f.dynamic_removed += removed[i];
        }
      } else {
        ++f.static_points;
        f.static_removed += removed[i];
      }
    }
  }

  f.ego_velocity_rmse =
      f.ego_valid > 0 ? std::sqrt(squared_error / static_cast<double>(f.ego_valid)) : kNan;
  f.dynamic_recall = f.dynamic_points > 0 ? static_cast<double>(f.dynamic_removed) /
                                                static_cast<double>(f.dynamic_points)
                                          : kNan;
  f.dynamic_recall_all = f.dynamic_points_all > 0 ? static_cast<double>(f.dynamic_removed_all) /
                                                        static_cast<double>(f.dynamic_points_all)
                                                  : kNan;
  f.static_wrongly_removed = f.static_points > 0 ? static_cast<double>(f.static_removed) /
                                                       static_cast<double>(f.static_points)
                                                 : kNan;
  f.median_ms_per_scan = quantile(times_ms, 0.5);
  f.p99_ms_per_scan = quantile(times_ms, 0.99);
  return f;
}

namespace {

const char* mode_name(core::SelectorMode mode) {
  return mode == core::SelectorMode::kSector ? "sector" : "scan";
}

}  // namespace

void print_text(const SelectorFigures& f, core::SelectorMode mode) {
  std::printf(
      "selector on %s (seed %llu, %s run), mode %s: %zu scans (%zu LiDAR, %zu radar, "
      "%zu hybrid)\n",
      f.scenario.c_str(), static_cast<unsigned long long>(f.seed),
      f.reused_run ? "cached" : "fresh", mode_name(mode), f.scans, f.scans_lidar, f.scans_radar,
      f.scans_hybrid);
  std::printf("ego-velocity: %zu of the %zu radar cycles the scans used valid, RMSE %.4f m/s\n",
              f.ego_valid,
              f.radar_cycles, f.ego_velocity_rmse);
  const Counts& d = f.degeneracy;
  std::printf(
      "degeneracy per scan: recall %.3f, precision %.3f (%zu true positive, %zu false "
      "positive, %zu missed, of %zu degraded scans)\n",
      d.recall(), d.precision(), d.true_positive, d.false_positive, d.false_negative,
      d.true_positive + d.false_negative);
  if (mode == core::SelectorMode::kSector) {
    const Counts& c = f.sectors;
    std::printf("degeneracy per sector: recall %.3f, precision %.3f (%zu degraded sectors)\n",
                c.recall(), c.precision(), c.true_positive + c.false_negative);
  }
  std::printf(
      "dynamic removal on LiDAR scans: recall %.3f in the radar's view (%zu of %zu points on "
      "moving objects), %.3f of all (%zu of %zu); static wrongly removed %.4f %% (%zu of %zu)\n",
      f.dynamic_recall, f.dynamic_removed, f.dynamic_points, f.dynamic_recall_all,
      f.dynamic_removed_all, f.dynamic_points_all, 100.0 * f.static_wrongly_removed,
      f.static_removed, f.static_points);
  std::printf("time per scan (ego-velocity + select, one thread): median %.3f ms, p99 %.3f ms\n",
              f.median_ms_per_scan, f.p99_ms_per_scan);
}

void print_json(const SelectorFigures& f, core::SelectorMode mode) {
  std::printf(
      "{\"scenario\": \"%s\", \"seed\": %llu, \"mode\": \"%s\", \"scans\": %zu, "
      "\"ego_velocity_rmse\": %s, \"degeneracy_recall\": %s, \"degeneracy_precision\": %s, "
      "\"sector_recall\": %s, \"sector_precision\": %s, \"dynamic_recall\": %s, "
      "\"dynamic_recall_all\": %s, "
      "\"static_wrongly_removed\": %s, \"median_ms_per_scan\": %s, \"p99_ms_per_scan\": %s}\n",
      f.scenario.c_str(), static_cast<unsigned long long>(f.seed), mode_name(mode), f.scans,
      json_number(f.ego_velocity_rmse).c_str(), json_number(f.degeneracy.recall()).c_str(),
      json_number(f.degeneracy.precision()).c_str(), json_number(f.sectors.recall()).c_str(),
      json_number(f.sectors.precision()).c_str(), json_number(f.dynamic_recall).c_str(),
      json_number(f.dynamic_recall_all).c_str(), json_number(f.static_wrongly_removed).c_str(),
      json_number(f.median_ms_per_scan).c_str(), json_number(f.p99_ms_per_scan).c_str());
}

}  // namespace lrodom::bench
