#pragma once
// Worlds, trajectories and the decoder round trip the LiDAR simulator tests share.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "drivers/velodyne/packet_decoder.hpp"
#include "drivers/velodyne/velodyne_model.hpp"
#include "drivers/velodyne/velodyne_packet.hpp"
#include "tools/sim/lidar/lidar_simulator.hpp"

namespace lrodom::sim::test {

inline constexpr double kDeg = std::numbers::pi / 180.0;

// Standing at the origin, heading +x, for the first 1000 s.
inline Trajectory standing_still() {
  TrajectoryConfig c;
  c.waypoints = {{0, 0, 0}, {10, 0, 0}};
  c.speed = {1.0, 2.0, 1000.0, 0.0, {}};
  return Trajectory(c);
}

inline Eigen::Isometry3d lidar_above_body(double height) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(0, 0, height);
  return t;
}

inline Ground flat_ground(std::uint8_t reflectivity) {
  return Ground{HeightField{}, Material{reflectivity, 0.0f, 0.0f}};
}

// A wall whose face toward the origin is the plane x = face_x, 40 m wide and 20 m high.
inline Solid wall_at(float face_x, Material material = {}) {
  return Solid{make_box({face_x + 0.5f, 0.0f, 0.0f}, {1.0f, 40.0f, 20.0f}, 0.0f), material};
}

inline LidarSimConfig exact_config() {
  LidarSimConfig c;
  c.range_noise = false;
  c.returns.dropouts = false;
  return c;
}

// True time (s) of record `record` (block * 32 + k) of a packet whose first firing is at
// first_firing_ns, from the manual's timing alone, for a sensor clock without drift: block b
// fires b * 110.592 us in, sequence k / 16 another 55.296 us, laser k % 16 another 2.304 us.
inline double firing_time_s(core::TimeNs first_firing_ns, std::size_t record) {
  const std::size_t b = record / 32;
  const std::size_t k = record % 32;
  return static_cast<double>(first_firing_ns) * 1e-9 + static_cast<double>(b) * 110.592e-6 +
         static_cast<double>(k / 16) * 55.296e-6 + static_cast<double>(k % 16) * 2.304e-6;
}

// The head azimuth (rad, clockwise from x) at true time t_s for 600 rpm from 0 at t = 0.
inline double azimuth_at_600rpm(double t_s) { return 3600.0 * t_s * kDeg; }

// One packet as the project's driver decodes it.
inline drivers::velodyne::DecodedPacket decode(const Vlp16DataPacket& bytes,
                                               std::uint32_t* timestamp_us = nullptr) {
  namespace vd = drivers::velodyne;
  vd::DataPacket parsed{};
  EXPECT_EQ(vd::parse_data_packet(bytes, parsed), vd::PacketStatus::kOk);
  if (timestamp_us != nullptr) *timestamp_us = parsed.timestamp_us;
  vd::DecodedPacket out{};
  vd::decode_returns(parsed, *vd::find_model_spec(core::LidarModel::kVlp16),
                     core::ReturnMode::kStrongest, out);
  return out;
}

// The VLP-16 manual's elevation of ring r (lasers sorted bottom up): -15 deg in 2 deg steps.
inline double elevation_of_ring(int ring) { return -15.0 + 2.0 * ring; }

inline double range_of(const drivers::velodyne::DecodedReturn& r) {
  return std::sqrt(double{r.x} * r.x + double{r.y} * r.y + double{r.z} * r.z);
}

}  // namespace lrodom::sim::test
