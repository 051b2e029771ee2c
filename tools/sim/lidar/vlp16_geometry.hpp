#pragma once
// The VLP-16's beam geometry and firing timing, from the VLP-16 user manual (laser table and
// "Precision azimuth calculation"). Written out here again rather than taken from
// drivers/velodyne, so that the decoder tests set one transcription against the other.

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>

#include "core/common/time.hpp"
#include "tools/sim/motion/angles.hpp"

namespace lrodom::sim {

inline constexpr std::size_t kVlp16Lasers = 16;
inline constexpr std::size_t kVlp16SequencesPerBlock = 2;
inline constexpr std::size_t kVlp16RecordsPerPacket = 12 * 32;

// Laser id 0..15 to its vertical angle (deg): the lasers interleave low and high beams.
inline constexpr std::array<double, kVlp16Lasers> kVlp16ElevationDeg = {
    -15, 1, -13, 3, -11, 5, -9, 7, -7, 9, -5, 11, -3, 13, -1, 15};

// One laser fires every 2.304 us; a sequence of 16 firings plus recharge lasts 55.296 us; a block
// holds two sequences and a packet 12 blocks, so 24 sequences per packet.
inline constexpr core::TimeNs kVlp16LaserNs = 2'304;
inline constexpr core::TimeNs kVlp16SequenceNs = 55'296;
inline constexpr core::TimeNs kVlp16BlockNs = kVlp16SequencesPerBlock * kVlp16SequenceNs;
inline constexpr core::TimeNs kVlp16PacketNs = 12 * kVlp16BlockNs;  // 1327.104 us

// Firing time of laser `laser` of sequence `sequence` (0 or 1) of block `block` after the
// packet's first firing.
constexpr core::TimeNs vlp16_firing_offset_ns(std::size_t block, std::size_t sequence,
                                              std::size_t laser) {
  return static_cast<core::TimeNs>(block) * kVlp16BlockNs +
         static_cast<core::TimeNs>(sequence) * kVlp16SequenceNs +
         static_cast<core::TimeNs>(laser) * kVlp16LaserNs;
}

// Unit beam direction in the LiDAR frame (x forward, y left, z up). Velodyne counts azimuth
// clockwise seen from above, hence the minus on y.
inline Eigen::Vector3d vlp16_beam_direction(double elevation_deg, double azimuth_deg) {
  const double el = elevation_deg * kDegToRad;
  const double az = azimuth_deg * kDegToRad;
  return {std::cos(el) * std::cos(az), -std::cos(el) * std::sin(az), std::sin(el)};
}

}  // namespace lrodom::sim
