#pragma once
// A smartmicro-like 4D radar riding on the simulated vehicle: each cycle it casts a jittered grid
// of rays over its field of view, keeps the detectable hits, reports a power-weighted sample of
// them with the paper's noise model plus a few clutter targets and multipath ghosts, and encodes
// the list as the sensor's CAN frames. The parameters and their sources are in radar_config.hpp;
// the selection in target_selection.hpp; the ghosts in multipath.hpp.
//
// Per cycle the one random stream is drawn in a fixed order (per ray its jitter and RCS
// fluctuation, then the spurious counts, the selection, and per target its noise: surface
// targets, ghosts, clutter), so one seed gives one output. After construction a cycle
// allocates nothing once the output vectors have grown to a cycle's size.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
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
#include "tools/sim/world/world.hpp"

namespace lrodom::sim {

// The world velocity of primitive `primitive_id` at time t, for moving objects. Without a hook
// every primitive is static.
using PrimitiveVelocity = std::function<Eigen::Vector3d(std::uint32_t primitive_id, TimeNs t)>;

class RadarSimulator {
 public:
  // Keeps references to trajectory and world, which must outlive it. Throws std::invalid_argument
  // for a bad config (validate()).
  RadarSimulator(const RadarConfig& config, const Trajectory& trajectory, const World& world,
                 PrimitiveVelocity velocity = {});

  // Measures at t: replaces `frames` with the cycle's 3 + 2 n frames (header mux 0, 1, 2, then
  // part A and part B of each target) and `truth` with the n targets in frame order, and returns
  // n. The frames' time_ns is t + frame_ready_delay_ns, for the bus scheduler to replace.
  std::size_t simulate_cycle(TimeNs t, std::vector<drivers::can::CanFrame>& frames,
                             std::vector<RadarTargetTruth>& truth);

  // The same against another world, for scenes that rebuild theirs as objects move. Ghost walls
  // come from the constructor's world.
  std::size_t simulate_cycle(TimeNs t, const World& world,
                             std::vector<drivers::can::CanFrame>& frames,
                             std::vector<RadarTargetTruth>& truth);

  const RadarConfig& config() const noexcept { return config_; }
  std::uint32_t cycles() const noexcept { return cycle_count_; }

 private:
  struct Candidate {
    Eigen::Vector3d world_position;
    std::uint32_t primitive_id;
    double rcs_dbsm;
  };

  void cast_candidates(const World& world, const RadarMotion& motion);
  std::size_t random_count(double expected);
  void add_surface_target(const Candidate& c, const RadarMotion& motion, TimeNs t,
                          std::vector<RadarTargetTruth>& truth);
  // Whether the source had an image to add.
  bool add_ghost(const RadarTargetTruth& source, const Candidate& c, const RadarMotion& motion,
                 TimeNs t, std::vector<RadarTargetTruth>& truth);
  void add_clutter(std::vector<RadarTargetTruth>& truth);
  void measure(RadarTargetTruth& target, double rcs_dbsm);
  Eigen::Vector3d velocity_of(std::uint32_t primitive_id, TimeNs t) const;

  RadarConfig config_;
  const Trajectory& trajectory_;
  const World& world_;
  PrimitiveVelocity velocity_;
  std::vector<MirrorWall> walls_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::uint32_t cycle_count_ = 0;
  // Per-cycle scratch, reserved once.
  std::vector<Candidate> candidates_;
  std::vector<double> candidate_power_;
  std::vector<std::pair<double, std::size_t>> keys_;
  std::vector<std::size_t> chosen_;
  std::vector<std::size_t> chosen_candidate_;  // candidate index of each surface truth entry
  std::vector<RadarTargetTruth> unsorted_;
};

}  // namespace lrodom::sim
