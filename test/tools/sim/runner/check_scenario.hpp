#pragma once
// A small scenario built in code, whose geometry the tests know in closed form, run once per test
// binary into a temporary directory; and readers of the files it wrote.
//
// The world: flat ground z = 0, a wall whose near face is the plane x = 19.5 (|y| <= 15, z <= 4),
// a pole (vertical cylinder at (8, 4), radius 0.15 m, 4 m tall) and one pedestrian walking back
// and forth along x = 10 between y = -3 and y = 3 at 1.2 m/s. The vehicle stands 0.5 s, drives
// 6 m along +x (1 m/s cruise, 1 s ramps) and stands again. Noise is off everywhere (range noise,
// drop-outs, radar, IMU), so only the wire formats' quantisation separates output from truth.
// Between 2.0 and 2.5 s after the start a dense smoke box (k = 5 / m) surrounds the vehicle, and
// the LiDAR packets between 1.0 and 1.3 s are deleted.

#include <Eigen/Geometry>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/time.hpp"
#include "tools/sim/labels/csv_table.hpp"
#include "tools/sim/runner/scenario_runner.hpp"
#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::sim::test {

inline constexpr core::TimeNs kStart = 1'780'308'000LL * core::kNsPerSec;
inline constexpr core::TimeNs kDuration = 3 * core::kNsPerSec;
inline constexpr core::TimeNs kSmokeBegin = kStart + 2'000'000'000;
inline constexpr core::TimeNs kSmokeEnd = kStart + 2'500'000'000;
inline constexpr core::TimeNs kDeletedBegin = kStart + 1'000'000'000;
inline constexpr core::TimeNs kDeletedEnd = kStart + 1'300'000'000;
inline constexpr float kWallFaceX = 19.5f;
inline const Eigen::Vector2f kPoleXy{8.0f, 4.0f};
inline constexpr float kPoleRadius = 0.15f;

inline std::unique_ptr<Scenario> make_check_scenario(std::uint64_t seed) {
  Material ground_material;
  ground_material.lidar_reflectivity = 60;
  ground_material.radar_rcs_dbsm = -5.0f;
  Material concrete;
  concrete.lidar_reflectivity = 45;
  concrete.radar_rcs_dbsm = 10.0f;
  std::vector<Solid> solids = {
      {make_box({20.0f, 0.0f, 2.0f}, {1.0f, 30.0f, 4.0f}, 0.0f), concrete},
      {Cylinder{{kPoleXy.x(), kPoleXy.y(), 0.0f}, kPoleRadius, 4.0f}, concrete},
  };
  World world(Ground{HeightField{}, ground_material}, std::move(solids));

  TrajectoryConfig tc;
  tc.waypoints = {{0.0, 0.0, 0.4}, {6.0, 0.0, 0.4}};
  tc.speed = {1.0, 1.0, 0.5, 0.5, {}};
  tc.start_ns = kStart;
  auto s = std::make_unique<Scenario>(std::move(world), Trajectory(tc));
  s->name = "check";
  s->seed = seed;
  s->start_ns = kStart;
  s->end_ns = kStart + kDuration;

  MovingObjectConfig walker;
  walker.waypoints = {{10.0, -3.0, 0.0}, {10.0, 3.0, 0.0}};
  walker.speed_mps = 1.2;
  walker.reference_ns = kStart;
  walker.material.lidar_reflectivity = 30;
  std::vector<MovingObject> objects;
  objects.emplace_back(walker);
  s->objects = MovingObjects(std::move(objects));

  SmokeVolumeConfig smoke;
  smoke.shape = PlumeShape::kBox;
  smoke.center = {3.0, 0.0, 1.0};
  smoke.extent = {12.0, 12.0, 4.0};
  smoke.density = {kSmokeBegin, 0.001, 0.5, 0.001, 5.0};
  s->smoke = SmokeField({SmokeVolume(smoke)});

  LidarSetup& lidar = s->lidar;
  lidar.body_from_lidar.translation() = Eigen::Vector3d(0.0, 0.0, 1.8);
  lidar.sim.start_ns = kStart;
  lidar.sim.clock = {1'700'000, 12.0, kStart};
  lidar.sim.range_noise = false;
  lidar.sim.returns.dropouts = false;
  lidar.sim.seed = seed * 3 + 1;
  lidar.gps = true;
  lidar.reference_latitude_deg = 48.0;
  lidar.reference_longitude_deg = 11.0;
  lidar.deleted = {{kDeletedBegin, kDeletedEnd}};

  RadarConfig& radar = s->radar.config;
  radar.radar_in_body = Eigen::Translation3d(0.9, 0.0, 0.2) *
                        Eigen::AngleAxisd(-2.0 * kDegToRad, Eigen::Vector3d::UnitY());
  radar.noise_enabled = false;
  radar.seed = seed * 3 + 2;
  s->radar.clock = {0, 25.0, kStart};

  s->imu.config.noise = false;
  s->imu.config.seed = seed * 3 + 3;
  s->imu.clock = {-3'100'000, -18.0, kStart};
  s->resolved_yaml = "name: check\n";
  return s;
}

// A fresh temporary directory for one run.
inline std::string make_run_dir() {
  std::string pattern = std::filesystem::temp_directory_path().string() + "/lrodom-sim-XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

// Runs the scenario into a fresh directory and removes it when destroyed.
class RunDir {
 public:
  explicit RunDir(const Scenario& scenario) : path_(make_run_dir()) {
    summary_ = run_scenario(scenario, path_);
  }
  ~RunDir() { std::filesystem::remove_all(path_); }
  RunDir(const RunDir&) = delete;
  RunDir& operator=(const RunDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const RunSummary& summary() const { return summary_; }

 private:
  std::string path_;
  RunSummary summary_;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The label files, as columns by name.
using Csv = CsvTable;

}  // namespace lrodom::sim::test
