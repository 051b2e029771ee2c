#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "drivers/smartmicro/radar_cycle_assembler.hpp"
#include "tools/sim/radar/radar_simulator.hpp"
#include "tools/sim/scene/moving_objects.hpp"

namespace lrodom::sim {
namespace {

namespace sm = drivers::smartmicro;
using drivers::can::CanFrame;

// Half steps of the V5 layout's fields.
constexpr double kRangeHalfStep = 0.02;
constexpr double kSpeedHalfStep = 0.02;
constexpr double kAzimuthHalfStep = 0.08 * kDegToRad;
constexpr double kElevationHalfStep = 0.02 * kDegToRad;
constexpr core::TimeNs kCycleNs = 50'000'000;

// A vehicle that stands at the origin facing +x until t = 100 s.
Trajectory standing() {
  TrajectoryConfig c;
  c.waypoints = {{0, 0, 0}, {50, 0, 0}};
  c.start_ns = 100 * core::kNsPerSec;
  return Trajectory(c);
}

// A wall whose face towards the radar lies in the plane x = wall_x, 60 m wide, 30 m high.
Solid wall_at(float wall_x, float rcs_dbsm = 10.0f) {
  Material m;
  m.radar_rcs_dbsm = rcs_dbsm;
  return {make_box({wall_x + 0.5f, 0, 0}, {1, 60, 30}, 0.0f), m};
}

RadarConfig quiet() {
  RadarConfig c;
  c.noise_enabled = false;
  c.clutter_fraction = 0.0;
  c.ghost_fraction = 0.0;
  return c;
}

// Feeds a cycle's frames to the driver's assembler; the scan when the last frame completes it.
std::optional<core::RadarScan> decode(sm::RadarCycleAssembler& assembler,
                                      const std::vector<CanFrame>& frames) {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const sm::FrameResult r = assembler.add_frame(frames[i]);
    if (r.outcome == sm::FrameOutcome::kCycleComplete) {
      if (i + 1 != frames.size()) return std::nullopt;
      return assembler.completed();
    }
    if (r.outcome != sm::FrameOutcome::kConsumed) return std::nullopt;
  }
  return std::nullopt;
}

// A street: flat ground, buildings on both sides, a car and a pole ahead, a curved drive at
// `cruise` m/s after a `ramp` s start.
struct Street {
  World world;
  Trajectory trajectory;
};

Street street(double cruise = 4.0, double ramp = 2.0) {
  Ground ground{HeightField{}, Material{}};
  ground.material.radar_rcs_dbsm = -5.0f;
  std::vector<Solid> solids;
  Material building;
  building.radar_rcs_dbsm = 10.0f;
  solids.push_back({make_box({40, 12, 5}, {100, 4, 10}, 0.0f), building});
  solids.push_back({make_box({40, -14, 5}, {100, 4, 10}, 0.1f), building});
  Material car;
  car.radar_rcs_dbsm = 15.0f;
  solids.push_back({make_box({25, 3, 0.8f}, {4.5f, 1.8f, 1.6f}, 0.3f), car});
  solids.push_back({Cylinder{{15, -3, 0}, 0.15f, 4.0f}, car});
  TrajectoryConfig tc;
  tc.waypoints = {{0, 0, 0}, {20, 2, 0}, {40, -1, 0}, {70, 3, 0}};
  tc.speed.cruise_speed_mps = cruise;
  tc.speed.ramp_duration_s = ramp;
  return {World(ground, std::move(solids)), Trajectory(tc)};
}

// Radar at the front bumper, 0.6 m up, pitched up by 3 deg and turned 10 deg to the left.
Eigen::Isometry3d bumper() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(2.0, 0.3, 0.6);
  t.linear() = (Eigen::AngleAxisd(10.0 * kDegToRad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(-3.0 * kDegToRad, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return t;
}

TEST(RadarSimulator, DecodesIntoACompleteCycleWithTheSimulatedCount) {
  const Street s = street();
  RadarConfig config;
  config.radar_in_body = bumper();
  RadarSimulator radar(config, s.trajectory, s.world);
  sm::RadarCycleAssembler assembler(sm::RadarCycleConfig{});
  std::vector<CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  for (int k = 0; k < 10; ++k) {
    const core::TimeNs t = 3 * core::kNsPerSec + k * kCycleNs;
    const std::size_t n = radar.simulate_cycle(t, frames, truth);
    ASSERT_GT(n, 20u);
    ASSERT_LE(n, config.max_targets);
    ASSERT_EQ(truth.size(), n);
    ASSERT_EQ(frames.size(), 3 + 2 * n);
    for (const auto& f : frames) EXPECT_EQ(f.time_ns, t + config.frame_ready_delay_ns);
    const auto scan = decode(assembler, frames);
    ASSERT_TRUE(scan.has_value()) << "cycle " << k;
    EXPECT_EQ(scan->count, n);
    EXPECT_EQ(scan->announced_targets, n);
    EXPECT_EQ(scan->cycle_count, static_cast<std::uint32_t>(k));
    EXPECT_NEAR(scan->cycle_duration_s, 0.05, 0.064e-3);
  }
  EXPECT_EQ(assembler.stats().dropped.total(), 0u);
}

// Every decoded target's Doppler against the radar's true velocity at the cycle's time, through
// the ramp, at cruise and braking, on the curve, so rotation and lever arm both matter.
void expect_static_doppler_true(const Street& s) {
  RadarConfig config = quiet();
  config.radar_in_body = bumper();
  RadarSimulator radar(config, s.trajectory, s.world);
  sm::RadarCycleAssembler assembler(sm::RadarCycleConfig{});
  std::vector<CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  int checked = 0;
  for (const double seconds : {1.0, 2.5, 5.0, 7.5, 10.0}) {
    const auto t = static_cast<core::TimeNs>(seconds * 1e9);
    radar.simulate_cycle(t, frames, truth);
    const auto scan = decode(assembler, frames);
    ASSERT_TRUE(scan.has_value());
    // The radar's velocity in its own frame, computed here from the trajectory.
    const BodyState b = s.trajectory.state(t);
    const Eigen::Matrix3d r_wb = b.orientation.toRotationMatrix();
    const Eigen::Matrix3d r_br = config.radar_in_body.linear();
    const Eigen::Vector3d v_radar =
        r_br.transpose() * (r_wb.transpose() * b.velocity +
                            b.angular_velocity.cross(config.radar_in_body.translation()));
    // Azimuth and elevation quantisation tilt the decoded direction by up to this.
    const double direction_error = std::hypot(kAzimuthHalfStep, kElevationHalfStep) + 1e-6;
    for (std::size_t i = 0; i < scan->count; ++i) {
      const core::RadarPoint& p = scan->points[i];
      const Eigen::Vector3d u = Eigen::Vector3d(p.x, p.y, p.z).normalized();
      const double expected = -u.dot(v_radar);
      EXPECT_NEAR(p.radial_speed_mps, expected,
                  kSpeedHalfStep + direction_error * v_radar.norm() + 1e-4)
          << "t " << seconds << " target " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(RadarSimulator, StaticDopplerIsTheProjectionOfTheTrueRadarVelocity) {
  expect_static_doppler_true(street());
}

TEST(RadarSimulator, StaticDopplerHoldsAtRoadSpeed) {
  // 15 m/s after a 3 s start (2.5 m/s at 1 s, cruising from 4.5 s, braking from 6.2 s).
  expect_static_doppler_true(street(15.0, 3.0));
}

TEST(RadarSimulator, ARangeDopplerCellHoldsAFewTargets) {
  // Standing still, everything static has Doppler 0, so the cells are the range bins alone. The
  // wall's face is 9 m ahead of the radar; over +-50 deg azimuth and +-15 deg elevation its
  // ranges run from 9 m to 9 / (cos 50 cos 15) = 14.5 m: 19 bins of 0.3 m, 3 targets each at
  // most, and every bin the wall spans is full (it has far more hits than that).
  const Trajectory trajectory = standing();
  std::vector<Solid> solids{wall_at(10.0f)};
  const World world(std::nullopt, std::move(solids));
  RadarConfig config = quiet();
  config.radar_in_body.translation() = Eigen::Vector3d(1.0, 0.0, 0.5);
  RadarSimulator radar(config, trajectory, world);
  std::vector<CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  radar.simulate_cycle(0, frames, truth);
  std::map<long, int> per_bin;
  for (const RadarTargetTruth& t : truth) ++per_bin[static_cast<long>(std::floor(t.range_m / 0.3))];
  for (const auto& [bin, n] : per_bin) EXPECT_LE(n, 3) << "bin " << bin;
  const double first_bin = std::floor(9.0 / 0.3);
  const double last_bin =
      std::floor(9.0 / (std::cos(50 * kDegToRad) * std::cos(15 * kDegToRad)) / 0.3);
  EXPECT_NEAR(static_cast<double>(truth.size()), 3.0 * (last_bin - first_bin + 1), 6.0);
}

TEST(RadarSimulator, WallAtKnownDistance) {
  // The body stands at the origin; the radar sits 1 m ahead of it and 0.5 m up, looking forward;
  // the wall's face is at x = 10 in the world, so 9 m ahead of the radar.
  const Trajectory trajectory = standing();
  std::vector<Solid> solids{wall_at(10.0f)};
  const World world(std::nullopt, std::move(solids));
  RadarConfig config = quiet();
  config.radar_in_body.translation() = Eigen::Vector3d(1.0, 0.0, 0.5);
  config.max_targets_per_cell = 0;  // geometry only: every hit may be a target
  RadarSimulator radar(config, trajectory, world);
  sm::RadarCycleAssembler assembler(sm::RadarCycleConfig{});
  std::vector<CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  radar.simulate_cycle(0, frames, truth);
  const auto scan = decode(assembler, frames);
  ASSERT_TRUE(scan.has_value());
  ASSERT_EQ(scan->count, config.max_targets);  // a wall filling the view has more hits than slots
  for (std::size_t i = 0; i < scan->count; ++i) {
    const RadarTargetTruth& tr = truth[i];
    EXPECT_EQ(tr.kind, RadarTargetKind::kSurface);
    EXPECT_EQ(tr.primitive_id, 0u);
    // Hand geometry: the ray at (az, el) meets the plane x = 9 at r = 9 / (cos el cos az).
    EXPECT_NEAR(tr.range_m, 9.0 / (std::cos(tr.elevation_rad) * std::cos(tr.azimuth_rad)), 1e-4);
    const core::RadarPoint& p = scan->points[i];
    EXPECT_NEAR(p.range_m, tr.range_m, kRangeHalfStep + 1e-4);
    EXPECT_NEAR(p.azimuth_rad, tr.azimuth_rad, kAzimuthHalfStep + 1e-6);
    EXPECT_NEAR(p.elevation_rad, tr.elevation_rad, kElevationHalfStep + 1e-6);
    // x from the decoded values: off 9 m by the range step and the angles' steps.
    const double x_tolerance =
        kRangeHalfStep +
        p.range_m * (std::abs(std::sin(p.azimuth_rad)) * kAzimuthHalfStep +
                     std::abs(std::sin(p.elevation_rad)) * kElevationHalfStep) +
        1e-4;
    EXPECT_NEAR(p.x, 9.0, x_tolerance);
    EXPECT_NEAR(p.radial_speed_mps, 0.0, kSpeedHalfStep);
  }
}

TEST(RadarSimulator, FieldOfViewAndRangeLimitsHold) {
  // Surfaces all around: the street, from many poses.
  const Street s = street();
  RadarConfig config;
  config.radar_in_body = bumper();
  config.max_range_m = 40.0;  // inside the street's extent, so the limit bites
  RadarSimulator radar(config, s.trajectory, s.world);
  std::vector<CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  for (int k = 0; k < 40; ++k) {
    radar.simulate_cycle(k * 5 * kCycleNs, frames, truth);
    for (const auto& tr : truth) {
      EXPECT_LE(std::abs(tr.azimuth_rad), config.azimuth_half_fov_rad + 1e-9);
      EXPECT_LE(std::abs(tr.elevation_rad), config.elevation_half_fov_rad + 1e-9);
      EXPECT_GE(tr.range_m, config.min_range_m - 1e-4);
      EXPECT_LE(tr.range_m, config.max_range_m + 1e-4);
    }
  }

  // A wall beyond the maximum range gives nothing, and so does one nearer than the minimum,
  // which hides everything behind it.
  const Trajectory still = standing();
  for (const float x : {151.5f, 0.8f}) {
    // The radar at x = 0.7 is 0.1 m from the near wall: 0.16 m at the corners of the view.
    std::vector<Solid> solids{wall_at(x), wall_at(20.0f)};
    if (x > 100.0f) solids.pop_back();
    const World world(std::nullopt, std::move(solids));
    RadarConfig c = quiet();
    c.radar_in_body.translation() = Eigen::Vector3d(0.7, 0, 0);
    RadarSimulator r(c, still, world);
    EXPECT_EQ(r.simulate_cycle(0, frames, truth), 0u) << "wall at " << x;
    EXPECT_EQ(frames.size(), 3u);
  }
}

TEST(RadarSimulator, NoiseMatchesTheConfiguredSigmas) {
  const Trajectory trajectory = standing();
  std::vector<Solid> solids{wall_at(20.0f)};
  const World world(std::nullopt, std::move(solids));
  RadarConfig config;
  config.clutter_fraction = 0.0;
  config.ghost_fraction = 0.0;
  RadarSimulator radar(config, trajectory, world);
  sm::RadarCycleAssembler assembler(sm::RadarCycleConfig{});
  std::vector<CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  double sum_r = 0, sum_az = 0, sum_el = 0, sum_v = 0, n = 0;
  for (int k = 0; k < 100; ++k) {
    radar.simulate_cycle(k * kCycleNs, frames, truth);
    const auto scan = decode(assembler, frames);
    ASSERT_TRUE(scan.has_value());
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const auto& tr = truth[i];
      // The wall's true geometry from the hand formula, not from the simulator's bookkeeping.
      const double r = 20.0 / (std::cos(tr.elevation_rad) * std::cos(tr.azimuth_rad));
      const double dr = (tr.measured.range_m - r) / (config.range_sigma_per_m * r);
      sum_r += dr * dr;
      const double daz = (tr.measured.azimuth_rad - tr.azimuth_rad) / config.azimuth_sigma_rad;
      sum_az += daz * daz;
      const double del =
          (tr.measured.elevation_rad - tr.elevation_rad) / config.elevation_sigma_rad;
      sum_el += del * del;
      // The decoded speed of a static target seen from a static radar is pure noise plus the
      // field's 0.04 m/s quantisation (variance 0.04^2 / 12).
      const double v = scan->points[i].radial_speed_mps;
      sum_v += v * v;
      n += 1;
    }
  }
  ASSERT_GT(n, 10000);
  EXPECT_NEAR(std::sqrt(sum_r / n), 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum_az / n), 1.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum_el / n), 1.0, 0.05);
  const double expected_v = std::sqrt(0.05 * 0.05 + 0.04 * 0.04 / 12.0);
  EXPECT_NEAR(std::sqrt(sum_v / n), expected_v, 0.05 * expected_v);
}

TEST(RadarSimulator, SameSeedSameFramesOtherSeedOtherFrames) {
  const Street s = street();
  RadarConfig config;
  config.radar_in_body = bumper();
  config.seed = 42;
  RadarSimulator a(config, s.trajectory, s.world);
  RadarSimulator b(config, s.trajectory, s.world);
  config.seed = 43;
  RadarSimulator c(config, s.trajectory, s.world);
  std::vector<CanFrame> fa, fb, fc;
  std::vector<RadarTargetTruth> ta, tb, tc;
  bool any_difference = false;
  for (int k = 0; k < 5; ++k) {
    const core::TimeNs t = 4 * core::kNsPerSec + k * kCycleNs;
    a.simulate_cycle(t, fa, ta);
    b.simulate_cycle(t, fb, tb);
    c.simulate_cycle(t, fc, tc);
    ASSERT_EQ(fa.size(), fb.size());
    for (std::size_t i = 0; i < fa.size(); ++i) {
      EXPECT_EQ(fa[i].id, fb[i].id);
      EXPECT_EQ(fa[i].data, fb[i].data);
    }
    if (fa.size() != fc.size()) {
      any_difference = true;
    } else {
      for (std::size_t i = 0; i < fa.size(); ++i) any_difference |= fa[i].data != fc[i].data;
    }
  }
  EXPECT_TRUE(any_difference);
}

// One moving box on a straight path from `from` to `to` (footprint centre) at speed_mps, at
// `from` at t = 0; its x is its heading, along the path.
MovingObjects one_box(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double speed_mps,
                      const Eigen::Vector3d& size) {
  MovingObjectConfig c;
  c.kind = ObjectKind::kCar;
  c.waypoints = {from, to};
  c.speed_mps = speed_mps;
  c.size = size;
  c.material.radar_rcs_dbsm = 15.0f;
  std::vector<MovingObject> list;
  list.emplace_back(c);
  return MovingObjects(std::move(list));
}

TEST(RadarSimulator, MovingObjectGetsItsDoppler) {
  // A static radar; a wall-sized box (1 m deep, 60 m wide, 30 m high) comes towards it at 2 m/s
  // along world -x, its face at x = 10 at t = 0.
  const Trajectory trajectory = standing();
  const World world(std::nullopt, {});
  const MovingObjects objects = one_box({10.5, 0, -15}, {-30, 0, -15}, 2.0, {1.0, 60.0, 30.0});
  RadarSimulator radar(quiet(), trajectory, world, &objects);
  sm::RadarCycleAssembler assembler(sm::RadarCycleConfig{});
  std::vector<CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  radar.simulate_cycle(0, frames, truth);
  const auto scan = decode(assembler, frames);
  ASSERT_TRUE(scan.has_value());
  ASSERT_GT(scan->count, 0u);
  for (std::size_t i = 0; i < scan->count; ++i) {
    EXPECT_TRUE(truth[i].moving);
    EXPECT_EQ(truth[i].primitive_id, MovingObjects::id_of(0));
    EXPECT_NEAR(truth[i].position.x(), 10.0, 1e-4);
    const core::RadarPoint& p = scan->points[i];
    const double ux = p.x / p.range_m;
    EXPECT_NEAR(p.radial_speed_mps, -2.0 * ux, kSpeedHalfStep + 2.0 * 2e-3);
  }
}

TEST(RadarSimulator, CarCrossingAheadOfAMovingRadar) {
  // The vehicle drives along +x at 4 m/s (cruise from 2 s on); the radar sits 1 m ahead of the
  // body and 0.5 m up, looking forward. A car crosses 40 m down the road along -y at 6 m/s, at
  // y = 0 at 5 s, with a wall behind it at x = 60.
  TrajectoryConfig tc;
  tc.waypoints = {{0, 0, 0}, {200, 0, 0}};
  tc.speed.cruise_speed_mps = 4.0;
  tc.speed.ramp_duration_s = 2.0;
  const Trajectory trajectory(tc);
  const World world(std::nullopt, {wall_at(60.0f)});
  const core::TimeNs t = 5 * core::kNsPerSec;
  const MovingObjects objects =
      one_box({40, 30, -0.75}, {40, -30, -0.75}, 6.0, {4.5, 1.8, 1.5});  // 30 m on at 5 s
  RadarConfig config = quiet();
  config.radar_in_body.translation() = Eigen::Vector3d(1.0, 0.0, 0.5);
  RadarSimulator radar(config, trajectory, world, &objects);
  std::vector<CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  radar.simulate_cycle(t, frames, truth);

  // From the trajectory: at cruise on the straight line the radar moves at (4, 0, 0) in the
  // world, and its frame is the world's axes, shifted to its position.
  const BodyState b = trajectory.state(t);
  ASSERT_NEAR(b.velocity.x(), 4.0, 1e-9);
  ASSERT_NEAR(b.velocity.y(), 0.0, 1e-9);
  const Eigen::Vector3d v_radar(4.0, 0.0, 0.0);
  const Eigen::Vector3d v_car(0.0, -6.0, 0.0);
  const Eigen::Vector3d radar_position = b.position + Eigen::Vector3d(1.0, 0.0, 0.5);
  int on_car = 0;
  int on_wall = 0;
  for (const RadarTargetTruth& tr : truth) {
    const Eigen::Vector3d u = tr.position.normalized();
    const Eigen::Vector3d world_point = radar_position + tr.position;
    if (tr.primitive_id == MovingObjects::id_of(0)) {
      EXPECT_TRUE(tr.moving);
      // On the car's box: its side towards the radar at x = 39.1, 2.25 m either side of y = 0.
      EXPECT_GE(world_point.x(), 39.1 - 1e-3);
      EXPECT_LE(world_point.x(), 40.9 + 1e-3);
      EXPECT_LE(std::abs(world_point.y()), 2.25 + 1e-3);
      EXPECT_NEAR(tr.radial_speed_mps, u.dot(v_car - v_radar), 1e-4);
      ++on_car;
    } else {
      EXPECT_EQ(tr.primitive_id, 0u);
      EXPECT_FALSE(tr.moving);
      EXPECT_NEAR(world_point.x(), 60.0, 1e-3);
      EXPECT_NEAR(tr.radial_speed_mps, -u.dot(v_radar), 1e-4);
      ++on_wall;
    }
    EXPECT_EQ(tr.measured.radial_speed_mps, tr.radial_speed_mps);  // noise off
  }
  EXPECT_GT(on_car, 10);
  EXPECT_GT(on_wall, 20);
}

TEST(RadarSimulator, ClutterAndGhostsAreLabelledAndAFewPercent) {
  // A radar driving along a long building on its left, with poles ahead to mirror.
  Material building;
  building.radar_rcs_dbsm = 10.0f;
  Material pole;
  pole.radar_rcs_dbsm = 15.0f;
  std::vector<Solid> solids;
  solids.push_back({make_box({50, 8, 5}, {120, 2, 10}, 0.0f), building});  // face at y = 7
  for (int i = 0; i < 6; ++i) {
    solids.push_back({Cylinder{{10.0f + 6.0f * static_cast<float>(i), 2, -1}, 0.2f, 4}, pole});
  }
  const World world(std::nullopt, std::move(solids));
  const Trajectory trajectory = standing();
  RadarConfig config;
  config.clutter_fraction = 0.05;
  config.ghost_fraction = 0.05;
  RadarSimulator radar(config, trajectory, world);
  std::vector<CanFrame> frames;
  std::vector<RadarTargetTruth> truth;
  double total = 0, clutter = 0, ghosts = 0;
  for (int k = 0; k < 50; ++k) {
    radar.simulate_cycle(k * kCycleNs, frames, truth);
    for (const auto& tr : truth) {
      total += 1;
      if (tr.kind == RadarTargetKind::kClutter) {
        clutter += 1;
        EXPECT_EQ(tr.primitive_id, kNoPrimitive);
      } else if (tr.kind == RadarTargetKind::kGhost) {
        ghosts += 1;
        EXPECT_NE(tr.primitive_id, kNoPrimitive);
        // An image lies behind the wall's face, 7 m to the left of the radar.
        EXPECT_GT(tr.position.y(), 7.0);
      }
    }
  }
  ASSERT_GT(total, 1000);
  EXPECT_NEAR(clutter / total, 0.05, 0.015);
  // Only the poles have images (targets on the wall mirror onto themselves), and the wall holds
  // most of the list, so fewer ghosts than asked for are made, but some are.
  EXPECT_GT(ghosts / total, 0.01);
  EXPECT_LE(ghosts / total, 0.05 + 0.015);
}

}  // namespace
}  // namespace lrodom::sim
