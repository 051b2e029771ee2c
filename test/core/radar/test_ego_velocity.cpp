// EgoVelocityEstimator on hand-built scans whose truth (velocity, which targets move, which are
// clutter) is known by construction.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "core/radar/ego_velocity.hpp"
#include "test/core/radar/radar_scene.hpp"

namespace lrodom::core {
namespace {

using test::add_static_grid;
using test::kDeg;
using test::make_target;
using test::push;

const Eigen::Vector3d kVelocity(1.2, -0.3, 0.05);

// Inputs are floats (positions and radial speeds, 24-bit mantissas), so "exact" means within the
// float rounding of v_d (~1e-7 m/s here) after the fit's modest amplification.
constexpr double kFloatTolerance = 1e-6;

std::vector<std::uint16_t> to_vector(std::span<const std::uint16_t> s) {
  return {s.begin(), s.end()};
}

std::vector<std::uint16_t> range_indices(std::uint16_t begin, std::uint16_t end) {
  std::vector<std::uint16_t> v;
  for (std::uint16_t i = begin; i < end; ++i) v.push_back(i);
  return v;
}

TEST(EgoVelocity, RecoversTheVelocityOfACleanStaticScene) {
  RadarScan scan;
  add_static_grid(scan, kVelocity);
  ASSERT_EQ(scan.count, 30);
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  ASSERT_EQ(e.status, EgoVelocityStatus::kValid) << to_string(e.status);
  EXPECT_TRUE(e.valid());
  EXPECT_LT((e.velocity - kVelocity).cwiseAbs().maxCoeff(), kFloatTolerance) << e.velocity;
  EXPECT_EQ(e.inliers, 30);
  EXPECT_LT(e.covariance.cwiseAbs().maxCoeff(), 1e-12) << e.covariance;
  EXPECT_EQ(to_vector(split.static_indices()), range_indices(0, 30));
  EXPECT_EQ(split.dynamic_count, 0);
  EXPECT_EQ(split.clutter_count, 0);
  EXPECT_EQ(split.gated_out, 0);
}

// 30 static targets, then 20 moving ones (40 %): 14 strong (people, cars), 6 weak (clutter).
RadarScan scene_with_movers() {
  RadarScan scan;
  add_static_grid(scan, kVelocity);
  for (int k = 0; k < 20; ++k) {
    const double az = (-45.0 + 4.5 * k) * kDeg;
    const double el = (k % 5 - 2) * 6.0 * kDeg;
    // Object velocities far from zero and from each other: |radial part| well above 0.15 m/s.
    const Eigen::Vector3d object(1.5 + 0.37 * k, (k % 2 ? 1.0 : -1.0) * (0.8 + 0.2 * k), 0.0);
    const double snr = k < 14 ? 25.0 : 7.0;
    push(scan, make_target(8.0 + 2.5 * k, az, el, kVelocity, object, snr));
  }
  return scan;
}

// A truck driving at 15 m/s towards the radar, passing close beside it, fills the list: 100
// targets on its side over 47.5 deg of azimuth and 24 deg of elevation, all moving with it, and
// `visible_static` targets of the static world round it.
RadarScan truck_filling_the_list(int visible_static) {
  RadarScan scan;
  const Eigen::Vector3d truck(-15.0, 0.0, 0.0);
  for (int k = 0; k < 100; ++k) {
    const double az = (12.0 + 2.5 * (k % 20)) * kDeg;
    const double el = (-12.0 + 6.0 * (k / 20)) * kDeg;
    push(scan, make_target(3.0 + 0.2 * (k % 7), az, el, kVelocity, truck, 30.0));
  }
  for (int k = 0; k < visible_static; ++k) {
    const double az = (-45.0 + 7.0 * k) * kDeg;
    const double el = (k % 3 - 1) * 8.0 * kDeg;
    push(scan, make_target(6.0 + 1.5 * k, az, el, kVelocity));
  }
  return scan;
}

TEST(EgoVelocity, APriorKeepsATruckFillingTheListFromPassingForTheStaticWorld) {
  const RadarScan scan = truck_filling_the_list(12);
  RadarSplit split;
  // Without a prior the truck has the most support: RANSAC takes the radar's velocity relative
  // to it, kVelocity - (-15, 0, 0).
  EgoVelocityEstimator blind{EgoVelocityConfig{}};
  const EgoVelocity locked = blind.estimate(scan, split);
  ASSERT_TRUE(locked.valid());
  EXPECT_NEAR(locked.velocity.x(), kVelocity.x() + 15.0, 1e-3);
  EXPECT_FALSE(locked.from_prior);
  // The odometry's prediction, 0.1 m/s off and that sure of it: the 12 static targets win.
  EgoVelocityEstimator guided{EgoVelocityConfig{}};
  const VelocityPrior prior{kVelocity + Eigen::Vector3d(0.1, 0.0, 0.0),
                            Eigen::Matrix3d::Identity() * 0.01};
  const EgoVelocity e = guided.estimate(scan, split, &prior);
  ASSERT_TRUE(e.valid()) << to_string(e.status);
  EXPECT_TRUE(e.from_prior);
  EXPECT_LT((e.velocity - kVelocity).cwiseAbs().maxCoeff(), kFloatTolerance) << e.velocity;
  EXPECT_EQ(e.inliers, 12);
  EXPECT_EQ(to_vector(split.static_indices()), range_indices(100, 112));
  EXPECT_EQ(split.dynamic_count, 100);
  EXPECT_EQ(split.gated_out, 0);
}

TEST(EgoVelocity, APriorWithTooLittleSupportLeavesRansacsAnswer) {
  // Only 4 static targets agree with the prior (min_prior_inliers 6): the prior may be what is
  // wrong, so the estimate stays RANSAC's and the odometry's gate decides.
  const RadarScan scan = truck_filling_the_list(4);
  RadarSplit split;
  EgoVelocityEstimator guided{EgoVelocityConfig{}};
  const VelocityPrior prior{kVelocity, Eigen::Matrix3d::Identity() * 0.01};
  const EgoVelocity e = guided.estimate(scan, split, &prior);
  ASSERT_TRUE(e.valid());
  EXPECT_FALSE(e.from_prior);
  EXPECT_NEAR(e.velocity.x(), kVelocity.x() + 15.0, 1e-3);
}

TEST(EgoVelocity, APriorThatAgreesChangesNothing) {
  const RadarScan scan = scene_with_movers();
  RadarSplit plain_split, guided_split;
  EgoVelocityEstimator plain{EgoVelocityConfig{}};
  EgoVelocityEstimator guided{EgoVelocityConfig{}};
  const VelocityPrior prior{kVelocity, Eigen::Matrix3d::Identity() * 0.01};
  const EgoVelocity a = plain.estimate(scan, plain_split);
  const EgoVelocity b = guided.estimate(scan, guided_split, &prior);
  EXPECT_FALSE(b.from_prior);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_EQ(to_vector(plain_split.static_indices()), to_vector(guided_split.static_indices()));
}

TEST(EgoVelocity, SeparatesMovingTargetsAndClutter) {
  const RadarScan scan = scene_with_movers();
  // Guard the scene itself: every mover really breaks the static equation.
  for (std::size_t i = 30; i < scan.count; ++i) {
    const RadarPoint& p = scan.points[i];
    const Eigen::Vector3d u = Eigen::Vector3d(p.x, p.y, p.z).normalized();
    ASSERT_GT(std::abs(u.dot(kVelocity) + p.radial_speed_mps), 0.5) << i;
  }
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  ASSERT_EQ(e.status, EgoVelocityStatus::kValid) << to_string(e.status);
  EXPECT_LT((e.velocity - kVelocity).cwiseAbs().maxCoeff(), kFloatTolerance) << e.velocity;
  EXPECT_EQ(e.inliers, 30);
  EXPECT_EQ(to_vector(split.static_indices()), range_indices(0, 30));
  EXPECT_EQ(to_vector(split.dynamic_indices()), range_indices(30, 44));
  EXPECT_EQ(split.clutter_count, 6);
  EXPECT_EQ(split.gated_out, 0);
}

TEST(EgoVelocity, StandingStillIsZeroVelocity) {
  RadarScan scan;
  for (int k = 0; k < 30; ++k) {
    // |v_d| < 0.03 m/s: sensor noise around zero.
    RadarPoint p = make_target(5.0 + k, (-40.0 + 3.0 * k) * kDeg, (k % 3 - 1) * 5.0 * kDeg,
                               Eigen::Vector3d::Zero());
    p.radial_speed_mps = static_cast<float>(0.029 * std::sin(1.7 * k));
    push(scan, p);
  }
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  ASSERT_EQ(e.status, EgoVelocityStatus::kZeroVelocity) << to_string(e.status);
  EXPECT_TRUE(e.valid());
  EXPECT_TRUE(e.velocity.isZero(0.0));
  EXPECT_EQ(e.inliers, 30);
  // Threshold 0.05 m/s as a 2-sigma bound: sigma 0.025 m/s per axis.
  EXPECT_TRUE(e.covariance.isApprox(Eigen::Matrix3d::Identity() * 0.025 * 0.025, 1e-12));
  EXPECT_EQ(split.static_count, 30);
}

TEST(EgoVelocity, StandingStillWithAFewMoversLabelsThem) {
  RadarScan scan;
  for (int k = 0; k < 24; ++k) {
    RadarPoint p = make_target(5.0 + k, (-40.0 + 3.0 * k) * kDeg, 0.0, Eigen::Vector3d::Zero());
    p.radial_speed_mps = static_cast<float>(0.02 * std::cos(2.3 * k));
    push(scan, p);
  }
  // 6 of 30 (20 %) moving: the 75th percentile is still a near-zero target.
  for (int k = 0; k < 6; ++k) {
    push(scan, make_target(10.0 + k, (10.0 * k - 25.0) * kDeg, 0.0, Eigen::Vector3d::Zero(),
                           Eigen::Vector3d(-1.0 - 0.5 * k, 0.0, 0.0), 25.0));
  }
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  ASSERT_EQ(e.status, EgoVelocityStatus::kZeroVelocity) << to_string(e.status);
  EXPECT_EQ(e.inliers, 24);
  EXPECT_EQ(to_vector(split.static_indices()), range_indices(0, 24));
  EXPECT_EQ(to_vector(split.dynamic_indices()), range_indices(24, 30));
}

TEST(EgoVelocity, SlowMotionIsNotZeroVelocity) {
  // 0.2 m/s forward: most |v_d| above 0.05 m/s, so the fit runs.
  const Eigen::Vector3d slow(0.2, 0.0, 0.0);
  RadarScan scan;
  add_static_grid(scan, slow);
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  ASSERT_EQ(e.status, EgoVelocityStatus::kValid) << to_string(e.status);
  EXPECT_LT((e.velocity - slow).norm(), kFloatTolerance);
}

TEST(EgoVelocity, TargetsInOneDirectionAreIllConditioned) {
  // All targets within 0.3 deg of one direction: cond(H^T H) ~ 1 / angle^2, far above 1000.
  RadarScan scan;
  for (int k = 0; k < 20; ++k) {
    push(scan, make_target(10.0 + k, (20.0 + 0.3 * std::sin(k)) * kDeg,
                           (5.0 + 0.3 * std::cos(k)) * kDeg, kVelocity));
  }
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  EXPECT_EQ(e.status, EgoVelocityStatus::kIllConditioned) << to_string(e.status);
  EXPECT_FALSE(e.valid());
  EXPECT_EQ(split.static_count, 0);
  EXPECT_EQ(split.dynamic_count, 0);
}

TEST(EgoVelocity, TargetsInOnePlaneAreIllConditioned) {
  // No elevation spread: v_z is unobservable and every 3-sample is degenerate.
  RadarScan scan;
  for (int k = 0; k < 20; ++k) {
    RadarPoint p = make_target(10.0 + k, (-40.0 + 4.0 * k) * kDeg, 0.0, kVelocity);
    p.z = 0.0f;
    push(scan, p);
  }
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  EXPECT_EQ(estimator.estimate(scan, split).status, EgoVelocityStatus::kIllConditioned);
}

TEST(EgoVelocity, TooFewTargets) {
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  RadarScan scan;
  EXPECT_EQ(estimator.estimate(scan, split).status, EgoVelocityStatus::kTooFewTargets);
  push(scan, make_target(10.0, 0.0, 0.0, kVelocity));
  push(scan, make_target(12.0, 30 * kDeg, 10 * kDeg, kVelocity));
  EXPECT_EQ(estimator.estimate(scan, split).status, EgoVelocityStatus::kTooFewTargets);
  // Three moving-radar targets determine v exactly but leave nothing to estimate the noise.
  push(scan, make_target(14.0, -30 * kDeg, -10 * kDeg, kVelocity));
  EXPECT_EQ(estimator.estimate(scan, split).status, EgoVelocityStatus::kTooFewTargets);
  // A fourth consistent target makes it work.
  push(scan, make_target(16.0, 10 * kDeg, -15 * kDeg, kVelocity));
  const EgoVelocity e = estimator.estimate(scan, split);
  EXPECT_EQ(e.status, EgoVelocityStatus::kValid) << to_string(e.status);
  EXPECT_LT((e.velocity - kVelocity).norm(), kFloatTolerance);
}

TEST(EgoVelocity, TooFewAgreeingTargets) {
  // Three static targets and a mover 5 m/s off: at most 3 agree, one short of a fit with noise.
  RadarScan scan;
  push(scan, make_target(10.0, -30 * kDeg, -10 * kDeg, kVelocity));
  push(scan, make_target(12.0, 0.0, 10 * kDeg, kVelocity));
  push(scan, make_target(14.0, 30 * kDeg, 0.0, kVelocity));
  push(scan, make_target(16.0, 10 * kDeg, -15 * kDeg, kVelocity, Eigen::Vector3d(5.0, 0.0, 0.0)));
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  EXPECT_EQ(e.status, EgoVelocityStatus::kTooFewTargets) << to_string(e.status);
  EXPECT_EQ(e.inliers, 3);
  EXPECT_EQ(split.static_count, 0);
}

TEST(EgoVelocity, LargeNoiseIsUncertain) {
  // Doppler noise of +-0.02 m/s (well inside the inlier threshold) on 8 targets: the fit's
  // sigma, about 0.02 m/s, exceeds limits tightened here to 1 mm/s.
  RadarScan scan;
  for (int k = 0; k < 8; ++k) {
    push(scan, make_target(10.0 + k, (-45.0 + 13.0 * k) * kDeg, (k % 3 - 1) * 15.0 * kDeg,
                           kVelocity, Eigen::Vector3d::Zero(), 20.0, k % 2 ? 0.02 : -0.02));
  }
  EgoVelocityConfig config;
  config.max_sigma_mps = Eigen::Vector3d::Constant(0.001);
  EgoVelocityEstimator estimator{config};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  EXPECT_EQ(e.status, EgoVelocityStatus::kUncertain) << to_string(e.status) << e.covariance;
  EXPECT_FALSE(e.valid());
  EXPECT_EQ(split.static_count, 0);
}

// Each gate limit rejects a target that would otherwise be an outlier (its Doppler is wrong).
struct GateCase {
  const char* name;
  double range_m, azimuth_deg, elevation_deg, snr_db;
};

class EgoVelocityGate : public ::testing::TestWithParam<GateCase> {};

TEST_P(EgoVelocityGate, RejectsTheTarget) {
  const GateCase& c = GetParam();
  RadarScan scan;
  add_static_grid(scan, kVelocity);
  push(scan, make_target(c.range_m, c.azimuth_deg * kDeg, c.elevation_deg * kDeg, kVelocity,
                         Eigen::Vector3d(3.0, 2.0, 0.0), c.snr_db));
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  ASSERT_EQ(e.status, EgoVelocityStatus::kValid);
  EXPECT_EQ(split.gated_out, 1);
  EXPECT_EQ(split.static_count, 30);
  EXPECT_EQ(split.dynamic_count, 0);
  EXPECT_EQ(split.clutter_count, 0);
}

INSTANTIATE_TEST_SUITE_P(Limits, EgoVelocityGate,
                         ::testing::Values(GateCase{"TooNear", 0.2, 0.0, 0.0, 20.0},
                                           GateCase{"TooFar", 101.0, 0.0, 0.0, 20.0},
                                           GateCase{"AzimuthLeft", 20.0, 61.0, 0.0, 20.0},
                                           GateCase{"AzimuthRight", 20.0, -61.0, 0.0, 20.0},
                                           GateCase{"ElevationUp", 20.0, 0.0, 61.0, 20.0},
                                           GateCase{"ElevationDown", 20.0, 0.0, -61.0, 20.0},
                                           GateCase{"WeakSnr", 20.0, 0.0, 0.0, 4.9}),
                         [](const ::testing::TestParamInfo<GateCase>& p) {
                           return std::string(p.param.name);
                         });

TEST(EgoVelocity, GateKeepsTargetsJustInside) {
  RadarScan scan;
  add_static_grid(scan, kVelocity);
  const Eigen::Vector3d mover(3.0, 2.0, 0.0);
  push(scan, make_target(0.3, 0.0, 0.0, kVelocity, mover, 20.0));
  push(scan, make_target(99.0, 0.0, 0.0, kVelocity, mover, 20.0));
  push(scan, make_target(20.0, 59.0 * kDeg, 0.0, kVelocity, mover, 20.0));
  push(scan, make_target(20.0, 0.0, -59.0 * kDeg, kVelocity, mover, 20.0));
  push(scan, make_target(20.0, 0.0, 0.0, kVelocity, mover, 5.1));  // clutter, but gated in
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  ASSERT_EQ(estimator.estimate(scan, split).status, EgoVelocityStatus::kValid);
  EXPECT_EQ(split.gated_out, 0);
  EXPECT_EQ(to_vector(split.dynamic_indices()), range_indices(30, 34));
  EXPECT_EQ(split.clutter_count, 1);
}

TEST(EgoVelocity, NonFiniteTargetsAreGatedOut) {
  RadarScan scan;
  add_static_grid(scan, kVelocity);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  RadarPoint p = make_target(20.0, 0.0, 0.0, kVelocity);
  p.radial_speed_mps = nan;
  push(scan, p);
  p = make_target(20.0, 0.0, 0.0, kVelocity);
  p.range_m = nan;
  push(scan, p);
  p = make_target(20.0, 0.0, 0.0, kVelocity);
  p.x = nan;
  push(scan, p);
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  ASSERT_EQ(e.status, EgoVelocityStatus::kValid);
  EXPECT_EQ(split.gated_out, 3);
  EXPECT_EQ(split.static_count, 30);
  EXPECT_TRUE(e.velocity.allFinite());
}

TEST(EgoVelocity, SplitIsClearedBetweenScans) {
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  estimator.estimate(scene_with_movers(), split);
  ASSERT_EQ(split.static_count, 30);
  RadarScan empty;
  estimator.estimate(empty, split);
  EXPECT_EQ(split.static_count, 0);
  EXPECT_EQ(split.dynamic_count, 0);
  EXPECT_EQ(split.clutter_count, 0);
  EXPECT_EQ(split.gated_out, 0);
}

// A noisy scan with movers and clutter, varied by k.
RadarScan noisy_scene(int k) {
  RadarScan scan = scene_with_movers();
  for (int i = 0; i < 30; ++i) {
    scan.points[i].radial_speed_mps += static_cast<float>(0.04 * std::sin(0.77 * (i + 31 * k)));
  }
  return scan;
}

TEST(EgoVelocity, SameSeedSameResults) {
  EgoVelocityConfig config;
  config.seed = 42;
  EgoVelocityEstimator a{config};
  EgoVelocityEstimator b{config};
  for (int k = 0; k < 20; ++k) {
    const RadarScan scan = noisy_scene(k);
    RadarSplit split_a, split_b;
    const EgoVelocity ea = a.estimate(scan, split_a);
    const EgoVelocity eb = b.estimate(scan, split_b);
    EXPECT_EQ(ea.status, eb.status);
    EXPECT_EQ(ea.velocity, eb.velocity);  // bitwise
    EXPECT_EQ(ea.covariance, eb.covariance);
    EXPECT_EQ(ea.inliers, eb.inliers);
    EXPECT_EQ(to_vector(split_a.static_indices()), to_vector(split_b.static_indices()));
    EXPECT_EQ(to_vector(split_a.dynamic_indices()), to_vector(split_b.dynamic_indices()));
  }
}

TEST(EgoVelocity, OtherSeedsAgreeOnCleanData) {
  const RadarScan scan = scene_with_movers();
  RadarSplit reference_split;
  const EgoVelocity reference =
      EgoVelocityEstimator{EgoVelocityConfig{}}.estimate(scan, reference_split);
  for (std::uint64_t seed : {2u, 7u, 12345u, 987654321u}) {
    EgoVelocityConfig config;
    config.seed = seed;
    RadarSplit split;
    const EgoVelocity e = EgoVelocityEstimator{config}.estimate(scan, split);
    EXPECT_EQ(e.status, EgoVelocityStatus::kValid);
    EXPECT_LT((e.velocity - reference.velocity).norm(), 1e-12) << seed;
    EXPECT_EQ(to_vector(split.static_indices()), to_vector(reference_split.static_indices()));
    EXPECT_EQ(to_vector(split.dynamic_indices()), to_vector(reference_split.dynamic_indices()));
  }
}

TEST(EgoVelocity, FullScanOfTargets) {
  // All 256 slots: indices and counts must not overflow.
  RadarScan scan;
  for (std::size_t k = 0; k < RadarScan::kCapacity; ++k) {
    const int i = static_cast<int>(k);
    const bool moving = k % 4 == 3;
    push(scan,
         make_target(5.0 + 0.3 * i, (-50.0 + 100.0 * ((i * 37) % 256) / 255.0) * kDeg,
                     (-15.0 + 30.0 * ((i * 11) % 256) / 255.0) * kDeg, kVelocity,
                     moving ? Eigen::Vector3d(2.0 + 0.01 * i, 1.0, 0.0) : Eigen::Vector3d::Zero(),
                     25.0));
  }
  EgoVelocityEstimator estimator{EgoVelocityConfig{}};
  RadarSplit split;
  const EgoVelocity e = estimator.estimate(scan, split);
  ASSERT_EQ(e.status, EgoVelocityStatus::kValid);
  EXPECT_LT((e.velocity - kVelocity).norm(), kFloatTolerance);
  EXPECT_EQ(split.static_count + split.dynamic_count + split.clutter_count + split.gated_out, 256);
  // Every mover's radial part is above 0.5 m/s in this field of view: all are outliers.
  EXPECT_EQ(split.static_count, 192);
  EXPECT_EQ(split.dynamic_count, 64);
}

}  // namespace
}  // namespace lrodom::core
