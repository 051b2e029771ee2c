#pragma once
// Parameters of the smartmicro-like 4D radar model, with the defaults issue 4 asks for.
//
// Noise follows the paper's model, which states the spreads as distances: sigma_r = 0.00215 r,
// lateral sigma_az = sin(0.5 deg) r, vertical sigma_el = sin(1 deg) r. Divided by r the lateral
// spreads are angle spreads independent of range: asin(sin(0.5 deg)) = 0.5 deg in azimuth and
// 1 deg in elevation, which is how they are stored and applied here.

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>

#include "core/common/time.hpp"
#include "tools/sim/motion/angles.hpp"
#include "tools/sim/wire/can_bus_clock.hpp"

namespace lrodom::sim {

struct RadarConfig {
  // T_br, the radar's pose in the body (IMU) frame: p_body = radar_in_body * p_radar.
  Eigen::Isometry3d radar_in_body = Eigen::Isometry3d::Identity();
  double cycle_rate_hz = 20.0;

  // Field of view, symmetric about the radar's x axis; azimuth positive to the left.
  double azimuth_half_fov_rad = 50.0 * kDegToRad;
  double elevation_half_fov_rad = 15.0 * kDegToRad;
  double min_range_m = 0.5;
  double max_range_m = 150.0;

  // Candidate scatterers: one ray per cell of an azimuth x elevation grid over the field of view,
  // jittered inside its cell each cycle so that successive cycles see different surface points.
  int azimuth_rays = 96;
  int elevation_rays = 24;

  // Resolution. A real radar finds its targets as peaks of a range-Doppler map and resolves only a
  // few angles in each range-Doppler cell, so a compact object moving as one body (a pedestrian,
  // a car) yields a handful of targets however many rays of this model hit it, while the static
  // world, whose Doppler changes with the angle, spreads over many cells. Of the candidates in one
  // cell of range_resolution_m by doppler_resolution_mps, the max_targets_per_cell strongest are
  // kept (0: no limit). Values typical of 77 GHz automotive radars, chosen rather than taken from
  // a data sheet: range resolution tens of centimetres, speed resolution about 0.1 m/s, a few
  // angles per cell.
  double range_resolution_m = 0.3;
  double doppler_resolution_mps = 0.1;
  std::size_t max_targets_per_cell = 3;

  // At most this many targets per cycle, clutter and ghosts included. The sensor's list holds 255
  // at most (8-bit count, ids base + 1 .. base + 255), and the bus must carry 3 + 2 n frames per
  // cycle within bus_share of its bit rate: validate() checks both.
  std::size_t max_targets = 128;
  std::uint32_t bus_bit_rate_bps = 1'000'000;
  double bus_share = 0.75;  // the rest is left to the IMU and other nodes
  std::uint32_t base_id = 0x400;

  // Received power in dB of the sensor's scale: power_at_1m_db + RCS - 40 log10(r / 1 m), the
  // radar equation's RCS / r^4. A candidate is detected when power - noise_floor_db (its SNR)
  // reaches min_snr_db. The defaults put a 0 dBsm surface at 150 m at about 13 dB SNR.
  double power_at_1m_db = 160.0;
  double noise_floor_db = 60.0;
  double min_snr_db = 6.0;

  // Measurement noise (see the top of the file); noise_enabled = false turns all of it off, the
  // RCS fluctuation included, leaving only the layout's quantisation.
  bool noise_enabled = true;
  double range_sigma_per_m = 0.00215;
  double azimuth_sigma_rad = 0.5 * kDegToRad;
  double elevation_sigma_rad = 1.0 * kDegToRad;
  double radial_speed_sigma_mps = 0.05;
  double rcs_sigma_db = 2.0;  // scintillation of a surface's RCS from cycle to cycle

  // Spurious targets, each as a fraction of the cycle's target count (a few percent each).
  double clutter_fraction = 0.03;
  double clutter_max_speed_mps = 5.0;  // clutter radial speed is uniform in +- this
  double ghost_fraction = 0.03;
  // Multipath ghosts mirror a true target across a vertical box face at least this large.
  double min_ghost_wall_area_m2 = 20.0;
  double ghost_loss_db = 6.0;  // the extra bounce's loss in RCS

  // Time from the measurement to the list being queued on the bus; the frames' time_ns is set to
  // the measurement time plus this, for the bus scheduler (CanBusClock) to replace.
  core::TimeNs frame_ready_delay_ns = 5'000'000;

  std::uint64_t seed = 1;
};

// Worst-case bits of one 8-byte target frame (135: 111 unstuffed, 24 stuff bits at most).
inline constexpr unsigned kWorstCaseTargetFrameBits = worst_case_frame_bits(8);

// The most targets whose 3 + 2 n frames fit into `bus_share` of one cycle's bus time, capped at
// the layout's 255.
std::size_t max_targets_on_bus(std::uint32_t bit_rate_bps, double cycle_rate_hz,
                               double bus_share) noexcept;

// Throws std::invalid_argument naming the field, its value and what is allowed.
void validate(const RadarConfig& config);

}  // namespace lrodom::sim
