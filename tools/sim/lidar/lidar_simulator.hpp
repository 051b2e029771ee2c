#pragma once
// The VLP-16 as a stream of data packets: each of a packet's 384 firings is cast through the
// world from where the LiDAR is at that firing's own time, so the vehicle's motion during the
// sweep is in the data exactly as a real sensor records it.
//
// Timing (VLP-16 manual): packet n's first firing is at start_ns + n * 1327.104 us; laser k of
// sequence f of block b fires vlp16_firing_offset_ns(b, f, k) later; the head turns at a constant
// rpm, and each block carries the azimuth of its first firing. The packet's timestamp is the
// sensor clock (true time + clock_offset_ns) at the first firing, in microseconds past the hour.
// The packet leaves the sensor when its 24 sequences are over: send_time = first firing +
// 1327.104 us, on the true time base; network latency is the capture writer's business.
//
// A beam meets the world through World::cast_all: each semi-transparent crossing (foliage) is
// passed with its material's pass probability, the first crossing not passed (or the first
// opaque one) is the surface. Then the drop-out rule of lidar_return_model.hpp, Gaussian range
// noise, and the max-range cut on the measured range. The encoder quantises to 2 mm.
//
// Random draws come from one seeded generator in firing order, so a seed and a configuration give
// identical packets. next_packet allocates nothing: memory stays flat however long the stream.

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <random>
#include <span>

#include "core/common/time.hpp"
#include "tools/sim/lidar/lidar_return_model.hpp"
#include "tools/sim/lidar/vlp16_geometry.hpp"
#include "tools/sim/motion/trajectory.hpp"
#include "tools/sim/wire/vlp16_encoder.hpp"
#include "tools/sim/world/world.hpp"

namespace lrodom::sim {

struct LidarSimConfig {
  double rpm = 600.0;                 // the VLP-16 runs 300..1200 rpm
  double azimuth_at_start_deg = 0.0;  // head azimuth at start_ns
  core::TimeNs start_ns = 0;          // first firing of the first packet
  core::TimeNs clock_offset_ns = 0;   // sensor clock minus true time
  bool range_noise = true;
  double range_noise_sigma_m = 0.03;  // VLP-16 data sheet: +-3 cm typical accuracy
  float max_range_m = 100.0f;         // data sheet range; measured ranges beyond are not sent
  LidarReturnModelConfig returns;
  std::uint64_t seed = 1;
};

enum class RayOutcome : std::uint8_t {
  kReturned,    // the record carries a range
  kNoSurface,   // nothing within max range (or every crossing passed)
  kDropped,     // a surface, but its echo was missed (drop-out rule)
  kOutOfRange,  // a surface, but the noisy range fell outside (0, max range]
};

// The truth behind one record of a packet, in record order (block * 32 + record).
struct RayTruth {
  RayOutcome outcome = RayOutcome::kNoSurface;
  float distance_m = 0.0f;         // true distance to the surface; 0 for kNoSurface
  std::uint32_t primitive_id = 0;  // World's id of that surface; meaningless for kNoSurface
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
};

class LidarSimulator {
 public:
  // Most crossings one beam considers; a beam that passes this many counts as kNoSurface.
  static constexpr std::size_t kMaxCrossings = 32;

  // `body_from_lidar`: the LiDAR's pose in the body frame (maps LiDAR-frame points into the
  // body frame, the sense of the config's sensor-to-body extrinsics). The world and trajectory
  // must outlive the simulator. Throws std::invalid_argument for a bad configuration.
  LidarSimulator(const World& world, const Trajectory& trajectory,
                 const Eigen::Isometry3d& body_from_lidar, const LidarSimConfig& config);

  // Writes the next packet. `truth` is either empty (not wanted) or at least
  // kVlp16RecordsPerPacket long.
  LidarPacketInfo next_packet(Vlp16DataPacket& packet, core::TimeNs& send_time,
                              std::span<RayTruth> truth) noexcept;

  // True time of the next packet's first firing.
  core::TimeNs next_packet_time() const noexcept;
  // Head azimuth (deg, [0, 360), clockwise from x) at true time t.
  double azimuth_deg(core::TimeNs t) const noexcept;
  // Where the LiDAR is at true time t: maps LiDAR-frame points into the world frame.
  Eigen::Isometry3d world_from_lidar(core::TimeNs t) const noexcept;

  const LidarSimStats& stats() const noexcept { return stats_; }

 private:
  Vlp16Record fire(core::TimeNs t, double azimuth_deg, std::size_t laser, RayTruth& truth) noexcept;

  const World& world_;
  const Trajectory& trajectory_;
  Eigen::Isometry3d body_from_lidar_;
  LidarSimConfig config_;
  std::uint64_t next_packet_ = 0;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::array<Vlp16Block, kVlp16Blocks> blocks_{};
  std::array<Hit, kMaxCrossings> hits_{};
  LidarSimStats stats_;
};

}  // namespace lrodom::sim
