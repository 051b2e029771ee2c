#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "test/tools/sim/lidar/lidar_test_support.hpp"

namespace lrodom::sim {
namespace {

using namespace test;  // NOLINT: the shared helpers of these tests

constexpr double kHeight = 1.8;  // of the LiDAR above the flat ground
constexpr std::uint32_t kPedestrianId = MovingObjects::id_of(0);

// One pedestrian (0.5 x 0.5 x 1.7 m) on the ground whose face towards the sensor is the plane
// x = face_x at t = 0, walking away along +x at speed_mps (0: standing).
MovingObjects pedestrian(double face_x, double speed_mps) {
  MovingObjectConfig c;
  c.waypoints = {{face_x + 0.25, 0.0, 0.0}, {face_x + 40.25, 0.0, 0.0}};
  c.speed_mps = speed_mps;
  c.material.lidar_reflectivity = 80;
  std::vector<MovingObject> list;
  list.emplace_back(c);
  return MovingObjects(std::move(list));
}

// Where a beam from the LiDAR at (0, 0, 1.8) meets the pedestrian whose face is at x = face_x,
// by hand: the beam crosses the plane x = X at |y| = X |tan az| and z = 1.8 + X tan(el) / cos(az).
enum class Meets { kFace, kMisses, kUnsure };
Meets meets_pedestrian(double el, double az, double face_x) {
  const double y = face_x * std::abs(std::tan(az));
  const double z_near = kHeight + face_x * std::tan(el) / std::cos(az);
  const double z_far = kHeight + (face_x + 0.5) * std::tan(el) / std::cos(az);
  if (y <= 0.24 && z_near >= 0.01 && z_near <= 1.69) return Meets::kFace;
  // Beyond the side at the face is beyond it further on; above the top at both faces is above.
  if (y >= 0.26 || std::min(z_near, z_far) >= 1.702) return Meets::kMisses;
  return Meets::kUnsure;
}

struct StaticExpectation {
  double distance;
  std::uint32_t id;
};

// Flat ground and the wall at x = 20 (World id 0), for a beam with cos(az) > 0.9.
StaticExpectation ground_or_wall(double el, double az) {
  const double wall = 20.0 / (std::cos(el) * std::cos(az));
  if (el < 0.0 && kHeight / std::sin(-el) < wall)
    return {kHeight / std::sin(-el), World::kGroundId};
  return {wall, 0};
}

TEST(LidarScene, StandingPedestrianHidesTheGroundAndWallBehindIt) {
  const World world(flat_ground(50), {wall_at(20.0f)});
  const Trajectory still = standing_still();
  const MovingObjects objects = pedestrian(5.0, 0.0);
  LidarSimulator sim(world, still, lidar_above_body(kHeight), exact_config(), {&objects, nullptr});
  std::array<RayTruth, kVlp16RecordsPerPacket> truth;
  int on_face = 0;
  int beside = 0;
  std::uint64_t moving_records = 0;
  for (int n = 0; n < 80; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    const LidarPacketInfo info = sim.next_packet(bytes, send, truth);
    drivers::velodyne::DataPacket parsed{};
    ASSERT_EQ(drivers::velodyne::parse_data_packet(bytes, parsed),
              drivers::velodyne::PacketStatus::kOk);
    for (std::size_t rec = 0; rec < kVlp16RecordsPerPacket; ++rec) {
      const RayTruth& rt = truth[rec];
      if (rt.distance_m > 0.0f && MovingObjects::is_moving_id(rt.primitive_id)) ++moving_records;
      const double az = azimuth_at_600rpm(firing_time_s(info.first_firing_ns, rec));
      if (std::cos(az) <= 0.9) continue;
      const double el = kVlp16ElevationDeg[rec % 16] * kDeg;
      EXPECT_EQ(rt.smoke, SmokeFate::kClear);
      const Meets m = meets_pedestrian(el, az, 5.0);
      if (m == Meets::kFace) {
        ASSERT_EQ(rt.outcome, RayOutcome::kReturned);
        EXPECT_EQ(rt.primitive_id, kPedestrianId);
        const double expected = 5.0 / (std::cos(el) * std::cos(az));
        EXPECT_NEAR(rt.distance_m, expected, 1e-4);
        EXPECT_NEAR(parsed.blocks[rec / 32].distance[rec % 32] * 0.002, expected, 0.0011);
        ++on_face;
      } else if (m == Meets::kMisses) {
        const StaticExpectation e = ground_or_wall(el, az);
        ASSERT_EQ(rt.outcome, RayOutcome::kReturned);
        EXPECT_EQ(rt.primitive_id, e.id);
        EXPECT_NEAR(rt.distance_m, e.distance, 1e-4 * e.distance);
        ++beside;
      }
    }
  }
  // The face spans +-2.9 deg of azimuth at 0.2 deg steps, for the 7 lasers from -15 to -3 deg,
  // over a bit more than one revolution.
  EXPECT_GT(on_face, 150);
  EXPECT_GT(beside, 5000);
  EXPECT_GE(moving_records, static_cast<std::uint64_t>(on_face));
  EXPECT_EQ(sim.stats().moving_hits, moving_records);
}

TEST(LidarScene, WalkingPedestrianRecedesBySpeedTimesTime) {
  constexpr double kSpeed = 1.5;
  const World world(flat_ground(50), {wall_at(20.0f)});
  const Trajectory still = standing_still();
  const MovingObjects objects = pedestrian(5.0, kSpeed);
  LidarSimulator sim(world, still, lidar_above_body(kHeight), exact_config(), {&objects, nullptr});
  std::array<RayTruth, kVlp16RecordsPerPacket> truth;
  // The face's x from each hit, against the firing time: a line of slope kSpeed.
  double n = 0, st = 0, sx = 0, stt = 0, stx = 0;
  double t_min = 1e9, t_max = -1e9;
  for (int p = 0; p < 80; ++p) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    const LidarPacketInfo info = sim.next_packet(bytes, send, truth);
    for (std::size_t rec = 0; rec < kVlp16RecordsPerPacket; ++rec) {
      const RayTruth& rt = truth[rec];
      const double t = firing_time_s(info.first_firing_ns, rec);
      const double az = azimuth_at_600rpm(t);
      if (std::cos(az) <= 0.9) continue;
      const double el = kVlp16ElevationDeg[rec % 16] * kDeg;
      const double face_x = 5.0 + kSpeed * t;
      const Meets m = meets_pedestrian(el, az, face_x);
      if (m == Meets::kFace) {
        ASSERT_EQ(rt.outcome, RayOutcome::kReturned);
        EXPECT_EQ(rt.primitive_id, kPedestrianId);
        EXPECT_NEAR(rt.distance_m, face_x / (std::cos(el) * std::cos(az)), 1e-4);
        const double x = rt.distance_m * std::cos(el) * std::cos(az);
        n += 1;
        st += t;
        sx += x;
        stt += t * t;
        stx += t * x;
        t_min = std::min(t_min, t);
        t_max = std::max(t_max, t);
      } else if (m == Meets::kMisses) {
        EXPECT_NE(rt.primitive_id, kPedestrianId);
      }
    }
  }
  ASSERT_GT(n, 150);
  ASSERT_GT(t_max - t_min, 0.09);  // hits from both passes of the head, one revolution apart
  const double slope = (n * stx - st * sx) / (n * stt - st * st);
  EXPECT_NEAR(slope, kSpeed, 1e-3);
  EXPECT_NEAR((sx - slope * st) / n, 5.0, 1e-4);
}

// A slab of smoke across the beams ahead, x in [3, 5], before a wall at x = 10: a beam at
// (el, az) crosses it over L = 2 / (cos el cos az).
SmokeField smoke_slab(double extinction, const SmokeReturnModel& model) {
  SmokeVolumeConfig c;
  c.shape = PlumeShape::kBox;
  c.center = {4.0, 0.0, kHeight};
  c.extent = {1.0, 50.0, 50.0};
  c.density.start_ns = -100 * core::kNsPerSec;
  c.density.ramp_up_s = 1.0;
  c.density.hold_s = 1000.0;
  c.density.peak_extinction_per_m = extinction;
  return SmokeField({SmokeVolume(c)}, model);
}

TEST(LidarScene, SmokeStopsBeamsAtTheBeerLambertRate) {
  constexpr double kExtinction = 0.3;
  SmokeReturnModel model;
  model.early_return_share = 0.3;
  model.min_reflectivity = 2;
  model.max_reflectivity = 6;
  const SmokeField smoke = smoke_slab(kExtinction, model);
  const World world(std::nullopt, {wall_at(10.0f)});
  const Trajectory still = standing_still();
  LidarSimulator sim(world, still, lidar_above_body(kHeight), exact_config(), {nullptr, &smoke});
  std::array<RayTruth, kVlp16RecordsPerPacket> truth;
  double expected_affected = 0.0;
  double variance = 0.0;
  int rays = 0;
  int affected = 0;
  int early = 0;
  std::uint64_t lost_records = 0;
  std::uint64_t early_records = 0;
  for (int p = 0; p < 160; ++p) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    const LidarPacketInfo info = sim.next_packet(bytes, send, truth);
    drivers::velodyne::DataPacket parsed{};
    ASSERT_EQ(drivers::velodyne::parse_data_packet(bytes, parsed),
              drivers::velodyne::PacketStatus::kOk);
    for (std::size_t rec = 0; rec < kVlp16RecordsPerPacket; ++rec) {
      const RayTruth& rt = truth[rec];
      lost_records += rt.outcome == RayOutcome::kSmokeLost ? 1 : 0;
      early_records += rt.outcome == RayOutcome::kSmokeReturn ? 1 : 0;
      const double az = azimuth_at_600rpm(firing_time_s(info.first_firing_ns, rec));
      if (std::cos(az) <= 0.9) continue;
      const double el = kVlp16ElevationDeg[rec % 16] * kDeg;
      const double c = std::cos(el) * std::cos(az);
      // The truth keeps the wall, whatever the smoke did.
      EXPECT_EQ(rt.primitive_id, 0u);
      EXPECT_NEAR(rt.distance_m, 10.0 / c, 1e-4 * 10.0 / c);
      const double p_stop = 1.0 - std::exp(-kExtinction * 2.0 / c);
      expected_affected += p_stop;
      variance += p_stop * (1.0 - p_stop);
      ++rays;
      const double range = parsed.blocks[rec / 32].distance[rec % 32] * 0.002;
      const int reflectivity = parsed.blocks[rec / 32].reflectivity[rec % 32];
      switch (rt.smoke) {
        case SmokeFate::kClear:
          EXPECT_EQ(rt.outcome, RayOutcome::kReturned);
          EXPECT_NEAR(range, 10.0 / c, 0.0011);
          break;
        case SmokeFate::kLost:
          ++affected;
          EXPECT_EQ(rt.outcome, RayOutcome::kSmokeLost);
          EXPECT_EQ(range, 0.0);
          break;
        case SmokeFate::kEarlyReturn:
          ++affected;
          ++early;
          EXPECT_EQ(rt.outcome, RayOutcome::kSmokeReturn);
          EXPECT_GE(range, 3.0 / c - 0.0011);
          EXPECT_LE(range, 5.0 / c + 0.0011);
          EXPECT_GE(reflectivity, 2);
          EXPECT_LE(reflectivity, 6);
          break;
      }
    }
  }
  ASSERT_GT(rays, 8000);
  // Binomial tolerances, 4 sigma: per ray 1 - exp(-k L), of those stopped the early share.
  EXPECT_NEAR(affected, expected_affected, 4.0 * std::sqrt(variance));
  EXPECT_NEAR(static_cast<double>(early) / affected, 0.3, 4.0 * std::sqrt(0.3 * 0.7 / affected));
  EXPECT_EQ(sim.stats().smoke_lost, lost_records);
  EXPECT_EQ(sim.stats().smoke_returns, early_records);
}

TEST(LidarScene, SameSeedSameBytesWithTheSceneOn) {
  const World world(flat_ground(15),
                    {wall_at(12.0f), Solid{Ellipsoid{{5.0f, 3.0f, 1.0f}, {2.0f, 2.0f, 2.0f}},
                                           Material{40, 0.0f, 0.4f}}});
  const Trajectory still = standing_still();
  const MovingObjects objects = pedestrian(4.0, 1.2);
  const SmokeField smoke = smoke_slab(0.2, {});
  auto run = [&](std::uint64_t seed, LidarSimStats& stats) {
    LidarSimConfig config;  // noise and drop-outs on
    config.seed = seed;
    LidarSimulator sim(world, still, lidar_above_body(kHeight), config, {&objects, &smoke});
    std::vector<std::uint8_t> bytes;
    for (int n = 0; n < 100; ++n) {
      Vlp16DataPacket p;
      core::TimeNs send = 0;
      sim.next_packet(p, send, {});
      bytes.insert(bytes.end(), p.begin(), p.end());
    }
    stats = sim.stats();
    return bytes;
  };
  LidarSimStats a, b, c;
  EXPECT_EQ(run(7, a), run(7, b));
  EXPECT_NE(run(7, a), run(8, c));
  EXPECT_EQ(a.smoke_lost, b.smoke_lost);
  EXPECT_EQ(a.smoke_returns, b.smoke_returns);
  EXPECT_EQ(a.moving_hits, b.moving_hits);
  // The scene was really in play.
  EXPECT_GT(a.smoke_lost, 0u);
  EXPECT_GT(a.smoke_returns, 0u);
  EXPECT_GT(a.moving_hits, 0u);
}

}  // namespace
}  // namespace lrodom::sim
