#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "test/tools/sim/lidar/lidar_test_support.hpp"

namespace lrodom::sim {
namespace {

using namespace test;  // NOLINT: the shared helpers of these tests

constexpr double kPacketsPerRevolution = 0.1 / 1327.104e-6;  // 75.35 at 600 rpm

TEST(LidarSimulator, FlatGroundGivesTheHandComputedRangePerLaser) {
  const World world(flat_ground(50), {});
  const Trajectory still = standing_still();
  LidarSimulator sim(world, still, lidar_above_body(1.8), exact_config());
  std::array<int, 16> returns_per_ring{};
  const int packets = 80;
  std::array<RayTruth, kVlp16RecordsPerPacket> truth;
  for (int n = 0; n < packets; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    sim.next_packet(bytes, send, truth);
    for (const RayTruth& t : truth) {
      if (t.outcome == RayOutcome::kReturned) {
        EXPECT_EQ(t.primitive_id, World::kGroundId);
      }
    }
    const auto decoded = decode(bytes);
    for (std::size_t i = 0; i < decoded.count; ++i) {
      const auto& r = decoded.returns[i];
      const double el = elevation_of_ring(r.ring);
      ASSERT_LT(el, 0.0) << "an upward laser returned";
      EXPECT_NEAR(range_of(r), 1.8 / std::sin(-el * kDeg), 0.002) << "ring " << int{r.ring};
      ++returns_per_ring[r.ring];
    }
  }
  // Every downward laser whose ground point lies within 100 m returns at every firing: -3 deg
  // reaches the ground at 34.4 m, -1 deg only at 103 m.
  for (int ring = 0; ring < 16; ++ring) {
    const bool in_range = ring < 7;
    EXPECT_EQ(returns_per_ring[static_cast<std::size_t>(ring)], in_range ? packets * 24 : 0)
        << "ring " << ring;
  }
}

TEST(LidarSimulator, WallGivesTheHandComputedRangePerAzimuth) {
  const World world(std::nullopt, {wall_at(10.0f)});
  const Trajectory still = standing_still();
  const LidarSimConfig config = exact_config();
  LidarSimulator sim(world, still, lidar_above_body(1.8), config);
  std::array<RayTruth, kVlp16RecordsPerPacket> truth;
  int checked = 0;
  for (int n = 0; n < 80; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    const LidarPacketInfo info = sim.next_packet(bytes, send, truth);
    // Truth against the head's true azimuth at each firing, from the manual's timing alone:
    // record k of block b fires b * 110.592 + (k / 16) * 55.296 + (k % 16) * 2.304 us in.
    for (std::size_t b = 0; b < 12; ++b) {
      for (std::size_t k = 0; k < 32; ++k) {
        const double t =
            static_cast<double>(info.first_firing_ns) * 1e-9 + static_cast<double>(b) * 110.592e-6 +
            static_cast<double>(k / 16) * 55.296e-6 + static_cast<double>(k % 16) * 2.304e-6;
        const double az = 3600.0 * t * kDeg;  // 10 rev/s from 0 at t = 0
        const double el = kVlp16ElevationDeg[k % 16] * kDeg;
        const RayTruth& rt = truth[b * 32 + k];
        if (std::cos(az) > 0.9) {
          ASSERT_EQ(rt.outcome, RayOutcome::kReturned);
          EXPECT_NEAR(rt.distance_m, 10.0 / (std::cos(el) * std::cos(az)), 1e-4);
        } else if (std::cos(az) < 0.0) {
          EXPECT_EQ(rt.outcome, RayOutcome::kNoSurface);
        }
      }
    }
    // Decoded ranges against the decoded azimuth. The decoder's azimuth is good to about
    // 0.015 deg, which moves the range by r tan(az) times that.
    const auto decoded = decode(bytes);
    for (std::size_t i = 0; i < decoded.count; ++i) {
      const auto& r = decoded.returns[i];
      const double az = r.azimuth_cdeg * 0.01 * kDeg;
      if (std::cos(az) < 0.87) continue;  // within 30 deg of the wall's normal
      const double el = elevation_of_ring(r.ring) * kDeg;
      const double expected = 10.0 / (std::cos(el) * std::cos(az));
      const double tolerance = 0.001 + expected * std::abs(std::tan(az)) * 0.015 * kDeg;
      EXPECT_NEAR(range_of(r), expected, tolerance);
      // Reflectivity 100 with the 0.3 falloff: 100 (1 - 0.3 (1 - cos(incidence))).
      const double cos_incidence = std::cos(el) * std::cos(az);
      EXPECT_NEAR(r.reflectivity, 100.0 * (1.0 - 0.3 * (1.0 - cos_incidence)), 1.0);
      ++checked;
    }
  }
  EXPECT_GT(checked, 80 * 384 / 6);
}

TEST(LidarSimulator, MovingSensorPointsLandOnTheWallWithPerFiringPoses) {
  TrajectoryConfig tc;
  tc.waypoints = {{0, 0, 0}, {5, 0.5, 0}, {10, 2, 0}, {15, 4.5, 0}};
  tc.speed = {2.0, 1.0, 0.0, 0.0, {}};
  const Trajectory moving(tc);
  Eigen::Isometry3d body_from_lidar = Eigen::Isometry3d::Identity();
  body_from_lidar.translation() = Eigen::Vector3d(0.3, 0.0, 1.8);
  body_from_lidar.linear() = Eigen::AngleAxisd(10.0 * kDeg, Eigen::Vector3d::UnitZ()).matrix();
  const World world(std::nullopt, {wall_at(20.0f)});
  LidarSimConfig config = exact_config();
  config.start_ns = 1'200'000'000;  // at cruise speed
  config.clock.offset_ns = 123'456'789;
  LidarSimulator sim(world, moving, body_from_lidar, config);

  // The true pose from the trajectory and the extrinsic, built here and not by the simulator.
  auto world_from_lidar = [&](double t_ns) {
    const BodyState s = moving.state(static_cast<core::TimeNs>(std::llround(t_ns)));
    Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
    w.linear() = s.orientation.toRotationMatrix();
    w.translation() = s.position;
    return w * body_from_lidar;
  };
  const Eigen::Isometry3d pose_at_start = world_from_lidar(1.2e9);
  double worst_excess = -1.0;  // largest miss beyond its tolerance; < 0 when all are within
  double worst_start_pose = 0.0;
  int checked = 0;
  for (int n = 0; n < 76; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    sim.next_packet(bytes, send, {});
    std::uint32_t timestamp_us = 0;
    const auto decoded = decode(bytes, &timestamp_us);
    for (std::size_t i = 0; i < decoded.count; ++i) {
      const auto& r = decoded.returns[i];
      const double az = r.azimuth_cdeg * 0.01 * kDeg;
      if (std::cos(az) < 0.87) continue;
      // Sensor clock back to true time; the microsecond timestamp costs at most 1 us (2 um).
      const double t = timestamp_us * 1e3 + r.time_offset_ns - 123'456'789.0;
      const Eigen::Isometry3d pose = world_from_lidar(t);
      const Eigen::Vector3d p(r.x, r.y, r.z);
      // Quantisation (1 mm) along the beam, plus the decoded azimuth's 0.015 deg moving the
      // point sideways, of which the part along the wall's normal counts.
      const Eigen::Vector3d sideways = pose.linear() * Eigen::Vector3d(-p.y(), p.x(), 0.0);
      const double tolerance = 0.001 + std::abs(sideways.x()) * 0.015 * kDeg;
      worst_excess = std::max(worst_excess, std::abs((pose * p).x() - 20) - tolerance);
      worst_start_pose = std::max(worst_start_pose, std::abs((pose_at_start * p).x() - 20));
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(worst_excess, 0.0);
  // Without the motion during the sweep the scan would smear by 2 m/s * 0.1 s.
  EXPECT_GT(worst_start_pose, 0.1);
}

TEST(LidarSimulator, DarkWallDropsAtTheDocumentedRate) {
  // 400 m wide, so that within 100 m every beam meets its front face (normal -x).
  const World world(std::nullopt, {Solid{make_box({10.5f, 0.0f, 0.0f}, {1.0f, 400.0f, 20.0f}, 0.0f),
                                         Material{2, 0.0f, 0.0f}}});
  const Trajectory still = standing_still();
  LidarSimConfig config = exact_config();
  config.returns.dropouts = true;
  LidarSimulator sim(world, still, lidar_above_body(1.8), config);
  std::array<RayTruth, kVlp16RecordsPerPacket> truth;
  double expected_drops = 0.0;
  double variance = 0.0;
  int drops = 0;
  for (int n = 0; n < 76; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    sim.next_packet(bytes, send, truth);
    for (std::size_t rec = 0; rec < kVlp16RecordsPerPacket; ++rec) {
      const RayTruth& rt = truth[rec];
      if (rt.outcome == RayOutcome::kNoSurface) continue;
      // The wall's normal is -x, so cos(incidence) = 10 m / distance; strength 0.02 cos.
      const double p = std::exp(-0.02 * (10.0 / rt.distance_m) / 0.02);
      expected_drops += p;
      variance += p * (1 - p);
      if (rt.outcome == RayOutcome::kDropped) ++drops;
    }
  }
  EXPECT_NEAR(drops, expected_drops, 4.0 * std::sqrt(variance));
  EXPECT_EQ(sim.stats().dropped, static_cast<std::uint64_t>(drops));
}

TEST(LidarSimulator, SemiTransparentCrossingPassesWithItsProbability) {
  Material bush{40, 0.0f, 0.5f};
  // A bush in front of the wall: every beam through the bush meets the wall behind it.
  const World world(std::nullopt, {wall_at(20.0f),
                                   Solid{Ellipsoid{{8.0f, 0.0f, 1.8f}, {1.0f, 8.0f, 8.0f}}, bush}});
  const Trajectory still = standing_still();
  LidarSimulator sim(world, still, lidar_above_body(1.8), exact_config());
  std::array<RayTruth, kVlp16RecordsPerPacket> truth;
  int on_bush = 0;
  int on_wall = 0;
  for (int n = 0; n < 76; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    sim.next_packet(bytes, send, truth);
    for (const RayTruth& rt : truth) {
      if (rt.outcome != RayOutcome::kReturned) continue;
      (rt.primitive_id == 1 ? on_bush : on_wall)++;
    }
  }
  // Every beam that crosses the bush either stops there or passes on to the wall.
  const auto passed = static_cast<double>(sim.stats().passed_crossings);
  const double crossing = on_bush + passed;
  ASSERT_GT(crossing, 5000);
  EXPECT_NEAR(on_bush, 0.5 * crossing, 4.0 * std::sqrt(0.25 * crossing));
  EXPECT_GE(on_wall, passed);
}

TEST(LidarSimulator, SameSeedSameBytesOtherSeedOtherBytes) {
  const World world(flat_ground(15),
                    {wall_at(12.0f), Solid{Ellipsoid{{5.0f, 3.0f, 1.0f}, {2.0f, 2.0f, 2.0f}},
                                           Material{40, 0.0f, 0.4f}}});
  const Trajectory still = standing_still();
  auto run = [&](std::uint64_t seed) {
    LidarSimConfig config;  // noise and drop-outs on
    config.seed = seed;
    LidarSimulator sim(world, still, lidar_above_body(1.8), config);
    std::vector<std::uint8_t> bytes;
    for (int n = 0; n < 100; ++n) {
      Vlp16DataPacket p;
      core::TimeNs send = 0;
      sim.next_packet(p, send, {});
      bytes.insert(bytes.end(), p.begin(), p.end());
    }
    return bytes;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(LidarSimulator, RangeNoiseHasTheConfiguredSigma) {
  const World world(std::nullopt, {wall_at(10.0f)});
  const Trajectory still = standing_still();
  LidarSimConfig config = exact_config();
  config.range_noise = true;  // sigma 0.03 m
  LidarSimulator sim(world, still, lidar_above_body(1.8), config);
  std::array<RayTruth, kVlp16RecordsPerPacket> truth;
  double sum = 0.0;
  double sum_sq = 0.0;
  int count = 0;
  for (int n = 0; n < 76; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    sim.next_packet(bytes, send, truth);
    drivers::velodyne::DataPacket parsed{};
    ASSERT_EQ(drivers::velodyne::parse_data_packet(bytes, parsed),
              drivers::velodyne::PacketStatus::kOk);
    for (std::size_t rec = 0; rec < kVlp16RecordsPerPacket; ++rec) {
      if (truth[rec].outcome != RayOutcome::kReturned) continue;
      const double measured = parsed.blocks[rec / 32].distance[rec % 32] * 0.002;
      const double e = measured - truth[rec].distance_m;
      sum += e;
      sum_sq += e * e;
      ++count;
    }
  }
  ASSERT_GT(count, 5000);
  const double mean = sum / count;
  // The 2 mm step adds 0.002^2 / 12 to the variance, negligible next to 0.03^2.
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.03 / std::sqrt(count));
  EXPECT_NEAR(std::sqrt(sum_sq / count - mean * mean), 0.03, 0.03 * 0.05);
}

TEST(LidarSimulator, TimestampIsTheSensorClockPastTheHour) {
  const World world(std::nullopt, {});
  const Trajectory still = standing_still();
  LidarSimConfig config = exact_config();
  constexpr core::TimeNs kHour = 3'600'000'000'000;
  config.start_ns = 5 * kHour - 2'000'000;  // 2 ms before the true hour
  config.clock.offset_ns = -1'500'250;      // sensor clock 1.50025 ms behind
  LidarSimulator sim(world, still, lidar_above_body(1.8), config);
  std::vector<std::uint32_t> stamps;
  for (int n = 0; n < 4; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    stamps.push_back(sim.next_packet(bytes, send, {}).timestamp_us);
  }
  // Sensor time of packet n: 1 h - 3.50025 ms + n * 1327.104 us, in whole microseconds past
  // the hour; packet 3 falls into the next hour.
  EXPECT_EQ(stamps[0], 3'599'996'499u);
  EXPECT_EQ(stamps[1], 3'599'997'826u);
  EXPECT_EQ(stamps[2], 3'599'999'153u);
  EXPECT_EQ(stamps[3], 481u);
}

TEST(LidarSimulator, DriftingClockPacesAndStampsThePackets) {
  const World world(std::nullopt, {});
  const Trajectory still = standing_still();
  LidarSimConfig config = exact_config();
  config.start_ns = 1'000'000'400;
  // sensor(t) = t + 2 s + 50e-6 (t - 0.5 s): at start_ns 3'000'025'400 ns (+25'000.02 ns drift).
  config.clock = SensorClock{2'000'000'000, 50.0, 500'000'000};
  LidarSimulator sim(world, still, lidar_above_body(1.8), config);
  constexpr double kPeriod = 1'327'104.0;
  constexpr double kRate = 1.0 + 50e-6;
  std::vector<LidarPacketInfo> infos;
  core::TimeNs previous_send = 0;
  for (int n = 0; n <= 1000; ++n) {
    const core::TimeNs predicted = sim.next_packet_time();
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    const LidarPacketInfo info = sim.next_packet(bytes, send, {});
    EXPECT_EQ(info.first_firing_ns, predicted);
    if (n > 0) {
      EXPECT_EQ(previous_send, info.first_firing_ns) << "packet " << n;
    }
    previous_send = send;
    // Paced by the sensor clock: sensor time s_n = 3'000'025'400 + n * period, true time
    // 0.5 s + (s_n - 2 s - 0.5 s) / (1 + 50e-6); the stamp is s_n to within the 1 ns rounding.
    const double s_n = 3'000'025'400.0 + n * kPeriod;
    const double t_n = 500'000'000.0 + (s_n - 2'500'000'000.0) / kRate;
    EXPECT_NEAR(static_cast<double>(info.first_firing_ns), t_n, 0.5 + 1e-6) << "packet " << n;
    EXPECT_GE(info.timestamp_us, static_cast<std::uint32_t>(std::floor((s_n - 1.0) / 1000.0)));
    EXPECT_LE(info.timestamp_us, static_cast<std::uint32_t>(std::floor((s_n + 1.0) / 1000.0)));
    if (n > 0) {
      const double spacing =
          static_cast<double>(info.first_firing_ns - infos.back().first_firing_ns);
      EXPECT_NEAR(spacing, kPeriod / kRate, 1.0) << "packet " << n;
    }
    infos.push_back(info);
  }
  // s_n sits 400 + 104 n ns past a microsecond for these, far from the rounding edge.
  EXPECT_EQ(infos[0].timestamp_us, 3'000'025u);
  EXPECT_EQ(infos[1].timestamp_us, 3'001'352u);
  EXPECT_EQ(infos[1000].timestamp_us, 4'327'129u);
  // 1000 periods of the fast clock are 66.35 us short of 1000 true periods.
  EXPECT_NEAR(static_cast<double>(infos[1000].first_firing_ns - infos[0].first_firing_ns),
              1000.0 * kPeriod / kRate, 1.0);
}

TEST(LidarSimulator, ClockWithoutDriftKeepsTheNominalPeriod) {
  const World world(std::nullopt, {});
  const Trajectory still = standing_still();
  LidarSimConfig config = exact_config();
  config.start_ns = 20'000'000'123;
  config.clock.offset_ns = -7'000'000'000;
  LidarSimulator sim(world, still, lidar_above_body(1.8), config);
  for (int n = 0; n < 10; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    const LidarPacketInfo info = sim.next_packet(bytes, send, {});
    const core::TimeNs expected = 20'000'000'123 + n * 1'327'104;
    EXPECT_EQ(info.first_firing_ns, expected);
    EXPECT_EQ(send, expected + 1'327'104);
    EXPECT_EQ(info.timestamp_us, static_cast<std::uint32_t>((expected - 7'000'000'000) / 1000));
  }
}

TEST(LidarSimulator, RejectsABadConfiguration) {
  const World world(std::nullopt, {});
  const Trajectory still = standing_still();
  LidarSimConfig config;
  config.rpm = 1500.0;
  EXPECT_THROW(LidarSimulator(world, still, lidar_above_body(1.8), config), std::invalid_argument);
  config = {};
  config.max_range_m = 200.0f;
  EXPECT_THROW(LidarSimulator(world, still, lidar_above_body(1.8), config), std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::sim
