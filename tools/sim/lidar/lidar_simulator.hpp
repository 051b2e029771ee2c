#pragma once
// The VLP-16 as a stream of data packets: each of a packet's 384 firings is cast through the
// world and the dynamic scene from where the LiDAR is at that firing's own time, so the vehicle's
// motion during the sweep, and the objects' motion, are in the data as a real sensor records them.
//
// Timing (VLP-16 manual): the sensor paces its packets and firings by its own clock
// (config.clock). Packet n's first firing is at sensor time s_n = clock.to_sensor(start_ns) +
// n * 1327.104 us, that is at true time clock.to_true(s_n), so a clock that runs fast by
// drift_ppm emits packets 1327.104 us / (1 + drift) apart in true time. Laser k of sequence f of
// block b fires vlp16_firing_offset_ns(b, f, k) of sensor time later (at 50 ppm the drift over a
// packet is 66 ns, too much to ignore next to the 2.304 us firing step). The head turns at a
// constant rpm of true time; each block carries the azimuth of its first firing. The packet's
// timestamp is clock.to_sensor(first firing), in microseconds past the hour. The packet leaves
// the sensor when its 24 sequences are over, at the next packet's first firing: send_time is
// clock.to_true(s_n + 1327.104 us), on the true time base; network latency is the capture
// writer's business.
//
// The LiDAR's pose at a firing is interpolated between its exact poses at the packet's first
// firing and at the next packet's (linear in position, spherical-linear in rotation): over the
// 1.3 ms of a packet the vehicle's acceleration leaves an error below 0.2 um, and evaluating the
// trajectory twice per packet rather than 384 times makes the LiDAR several times faster. The
// moving objects are evaluated once per packet the same way (MovingObjectsSnapshot).
//
// A beam meets the scene in this order:
//   1. the moving objects (LidarScene::objects) at the firing's instant: the nearest box within
//      max range, opaque whatever its material's pass probability;
//   2. the static world through World::cast_all up to that box (or max range): each
//      semi-transparent crossing (foliage) is passed with its material's pass probability, the
//      first crossing not passed (or the first opaque one) is the surface; a box nearer than
//      every static surface is the surface;
//   3. the smoke (LidarScene::smoke) between the sensor and that surface (or max range when there
//      is none), SmokeField::decide: a lost beam leaves the record empty (kSmokeLost), an early
//      return is recorded at its distance with the smoke's reflectivity (kSmokeReturn), after
//      range noise and the max-range cut; drop-outs do not apply to it, the smoke model has
//      already decided that it returns;
//   4. a clear beam with a surface: the drop-out rule of lidar_return_model.hpp, Gaussian range
//      noise, and the max-range cut on the measured range.
// The encoder quantises to 2 mm.
//
// Random draws come from one seeded generator in firing order; per firing: one uniform per
// semi-transparent crossing considered, then SmokeField::decide's draws (none for a beam that
// crosses no smoke), then the drop-out uniform (only where its probability is above 0), then the
// range-noise normal (only where noise is on). So a seed, a configuration and a scene give
// identical packets. next_packet allocates nothing: memory stays flat however long the stream.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <span>

#include "core/common/time.hpp"
#include "tools/sim/lidar/lidar_return_model.hpp"
#include "tools/sim/lidar/vlp16_geometry.hpp"
#include "tools/sim/motion/sensor_clock.hpp"
#include "tools/sim/motion/trajectory.hpp"
#include "tools/sim/scene/moving_objects.hpp"
#include "tools/sim/scene/moving_objects_snapshot.hpp"
#include "tools/sim/scene/smoke_field.hpp"
#include "tools/sim/wire/vlp16_encoder.hpp"
#include "tools/sim/world/world.hpp"

namespace lrodom::sim {

struct LidarSimConfig {
  double rpm = 600.0;                 // the VLP-16 runs 300..1200 rpm
  double azimuth_at_start_deg = 0.0;  // head azimuth at start_ns
  core::TimeNs start_ns = 0;          // first firing of the first packet, true time
  SensorClock clock;                  // the sensor's clock against true time: paces and stamps
  bool range_noise = true;
  double range_noise_sigma_m = 0.03;  // VLP-16 data sheet: +-3 cm typical accuracy
  float max_range_m = 100.0f;         // data sheet range; measured ranges beyond are not sent
  LidarReturnModelConfig returns;
  std::uint64_t seed = 1;
};

// What moves or obscures, both optional. The pointees must outlive the simulator.
struct LidarScene {
  const MovingObjects* objects = nullptr;
  const SmokeField* smoke = nullptr;
};

enum class RayOutcome : std::uint8_t {
  kReturned,     // the record carries a range from the surface
  kNoSurface,    // nothing within max range (or every crossing passed), and smoke let it be
  kDropped,      // a surface, but its echo was missed (drop-out rule)
  kOutOfRange,   // the noisy range (surface or smoke) fell outside [1 mm, max range]
  kSmokeLost,    // smoke absorbed or scattered the beam: no return
  kSmokeReturn,  // the record carries an early return from inside the plume
};

// The truth behind one record of a packet, in record order (block * 32 + record).
struct RayTruth {
  core::TimeNs time_ns = 0;  // the firing's true time
  RayOutcome outcome = RayOutcome::kNoSurface;
  // True distance to the surface the beam would hit without smoke; 0 iff no surface within max
  // range (so a smoke outcome with 0 is a beam that would have seen nothing anyway).
  float distance_m = 0.0f;
  // That surface: World's id, or a MovingObjects id (MovingObjects::is_moving_id); meaningless
  // when distance_m == 0.
  std::uint32_t primitive_id = 0;
  SmokeFate smoke = SmokeFate::kClear;  // what smoke did to the beam
};

struct LidarPacketInfo {
  core::TimeNs first_firing_ns = 0;  // true time
  std::uint32_t timestamp_us = 0;    // as written in the packet
};

struct LidarSimStats {
  std::uint64_t packets = 0;
  std::uint64_t returned = 0;
  std::uint64_t no_surface = 0;
  std::uint64_t dropped = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t passed_crossings = 0;  // semi-transparent crossings a beam went through
  std::uint64_t smoke_lost = 0;        // kSmokeLost records
  std::uint64_t smoke_returns = 0;     // kSmokeReturn records (cut early returns: out_of_range)
  std::uint64_t moving_hits = 0;       // beams whose surface is a moving object, whatever became
                                       // of them
};

class LidarSimulator {
 public:
  // Most crossings one beam considers; a beam that passes this many counts as kNoSurface.
  static constexpr std::size_t kMaxCrossings = 32;

  // `body_from_lidar`: the LiDAR's pose in the body frame (maps LiDAR-frame points into the
  // body frame, the sense of the config's sensor-to-body extrinsics). The world, trajectory and
  // scene must outlive the simulator. Throws std::invalid_argument for a bad configuration.
  LidarSimulator(const World& world, const Trajectory& trajectory,
                 const Eigen::Isometry3d& body_from_lidar, const LidarSimConfig& config,
                 LidarScene scene = {});

  // Writes the next packet. `truth` is either empty (not wanted) or at least
  // kVlp16RecordsPerPacket long.
  LidarPacketInfo next_packet(Vlp16DataPacket& packet, core::TimeNs& send_time,
                              std::span<RayTruth> truth) noexcept;

  // True time of the next packet's first firing (see the file comment for the pacing).
  core::TimeNs next_packet_time() const noexcept;
  // True time at which the next packet leaves the sensor (after its last firing).
  core::TimeNs next_send_time() const noexcept;
  // Head azimuth (deg, [0, 360), clockwise from x) at true time t.
  double azimuth_deg(core::TimeNs t) const noexcept;
  // Where the LiDAR is at true time t: maps LiDAR-frame points into the world frame.
  Eigen::Isometry3d world_from_lidar(core::TimeNs t) const noexcept;

  const LidarSimStats& stats() const noexcept { return stats_; }

 private:
  Vlp16Record fire(const Eigen::Isometry3d& pose, core::TimeNs t, double azimuth_deg,
                   std::size_t laser, RayTruth& truth) noexcept;
  // The nearest surface the beam meets (steps 1 and 2 of the file comment); null for none.
  // A moving object's hit is copied into moving_hit_, so the pointer stays valid until the
  // next call.
  const Hit* find_surface(const Ray& ray, core::TimeNs t) noexcept;
  // A surface return that smoke let through (step 4).
  Vlp16Record surface_return(const Ray& ray, const Hit& surface, RayTruth& truth) noexcept;
  // The range a record carries for a true distance: with range noise, nullopt when it falls
  // outside [1 mm, max range] (below 1 mm the 2 mm field reads 0, "no return").
  std::optional<double> measured_range(double distance) noexcept;

  const World& world_;
  const Trajectory& trajectory_;
  Eigen::Isometry3d body_from_lidar_;
  LidarSimConfig config_;
  LidarScene scene_;
  core::TimeNs start_sensor_ns_;  // the sensor clock at start_ns: packet n is period n later
  std::uint64_t next_packet_ = 0;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<Vlp16Block, kVlp16Blocks> blocks_{};
  std::array<Hit, kMaxCrossings> hits_{};
  Hit moving_hit_{};
  MovingObjectsSnapshot objects_now_;
  LidarSimStats stats_;
};

}  // namespace lrodom::sim
