#pragma once
// A smartmicro-like 4D radar riding on the simulated vehicle: each cycle it casts a jittered grid
// of rays over its field of view, keeps the detectable hits, reports a power-weighted sample of
// them with the paper's noise model plus a few clutter targets and multipath ghosts, and encodes
// the list as the sensor's CAN frames. The parameters and their sources are in radar_config.hpp;
// the selection in target_selection.hpp; the ghosts in multipath.hpp.
//
// Each ray meets the static world and the moving objects as they stand at the cycle's instant;
// the nearer wins. A target carries the world velocity of the very point it lies on (zero on the
// static world, MovingHit::velocity on an object, so a turning car's front and back differ), and
// so does its ghost. Only the static world's walls make ghosts. Smoke is not modelled here: the
// radar's wavelength passes it (smoke_volume.hpp).
//
// Per cycle the one random stream is drawn in a fixed order (per ray its jitter and RCS
// fluctuation, then the spurious counts, the selection, and per target its noise: surface
// targets, ghosts, clutter), so one seed gives one output. After construction a cycle
// allocates nothing once the output vectors have grown to a cycle's size.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"
#include "tools/sim/motion/trajectory.hpp"
#include "tools/sim/radar/multipath.hpp"
#include "tools/sim/radar/radar_config.hpp"
#include "tools/sim/radar/radar_geometry.hpp"
#include "tools/sim/radar/radar_target.hpp"
#include "tools/sim/scene/moving_objects.hpp"
#include "tools/sim/scene/moving_objects_snapshot.hpp"
#include "tools/sim/world/world.hpp"

namespace lrodom::sim {

class RadarSimulator {
 public:
  // Keeps references to trajectory, world and objects (null: none move), which must outlive it.
  // Throws std::invalid_argument for a bad config (validate()).
  RadarSimulator(const RadarConfig& config, const Trajectory& trajectory, const World& world,
                 const MovingObjects* objects = nullptr);

  // Measures at t: replaces `frames` with the cycle's 3 + 2 n frames (header mux 0, 1, 2, then
  // part A and part B of each target) and `truth` with the n targets in frame order, and returns
  // n. The frames' time_ns is t + frame_ready_delay_ns, for the bus scheduler to replace.
  std::size_t simulate_cycle(TimeNs t, std::vector<drivers::can::CanFrame>& frames,
                             std::vector<RadarTargetTruth>& truth);

  const RadarConfig& config() const noexcept { return config_; }
  std::uint32_t cycles() const noexcept { return cycle_count_; }

 private:
  struct Candidate {
    Eigen::Vector3d world_position;
    Eigen::Vector3d world_velocity;  // of the surface point, world frame
    std::uint32_t primitive_id;
    double rcs_dbsm;
  };

  void cast_candidates(const RadarMotion& motion, TimeNs t);
  // Keeps the strongest max_targets_per_cell candidates of each range-Doppler cell.
  void limit_per_resolution_cell(const RadarMotion& motion);
  std::size_t random_count(double expected);
  void add_surface_target(const Candidate& c, const RadarMotion& motion,
                          std::vector<RadarTargetTruth>& truth);
  // Whether the source had an image to add.
  bool add_ghost(const RadarTargetTruth& source, const Candidate& c, const RadarMotion& motion,
                 std::vector<RadarTargetTruth>& truth);
  void add_clutter(std::vector<RadarTargetTruth>& truth);
  void measure(RadarTargetTruth& target, double rcs_dbsm);

  RadarConfig config_;
  const Trajectory& trajectory_;
  const World& world_;
  const MovingObjects* objects_;
  MovingObjectsSnapshot objects_now_;  // the objects at the cycle's instant
  std::vector<MirrorWall> walls_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::uint32_t cycle_count_ = 0;
  // Per-cycle scratch, reserved once.
  std::vector<Candidate> candidates_;
  std::vector<double> candidate_power_;
  std::vector<std::pair<double, std::size_t>> keys_;
  std::vector<std::pair<std::pair<std::int64_t, std::int64_t>, std::size_t>> cells_;
  std::vector<std::size_t> chosen_;
  std::vector<std::size_t> chosen_candidate_;  // candidate index of each surface truth entry
  std::vector<RadarTargetTruth> unsorted_;
};

}  // namespace lrodom::sim
