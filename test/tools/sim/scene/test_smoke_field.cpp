#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "tools/sim/scene/scan_smoke_counts.hpp"
#include "tools/sim/scene/smoke_field.hpp"

namespace lrodom::sim {
namespace {

constexpr TimeNs kSec = core::kNsPerSec;

// A sphere of radius 2 m at 10 m on x with k = 0.3 1/m: a ray along x crosses a 4 m chord,
// tau = 1.2, and is stopped with probability 1 - exp(-1.2) = 0.699.
SmokeField one_plume(double k = 0.3) {
  SmokeVolumeConfig c;
  c.center = {10.0, 0.0, 0.0};
  c.extent = {2.0, 2.0, 2.0};
  c.density.start_ns = -100 * kSec;
  c.density.ramp_up_s = 1.0;
  c.density.hold_s = 1000.0;
  c.density.peak_extinction_per_m = k;
  return SmokeField({SmokeVolume(c)});
}

const Ray kAlongX{{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};

TEST(SmokeField, StoppedFractionMatchesBeerLambert) {
  const SmokeField field = one_plume();
  std::mt19937_64 rng(42);
  constexpr int kRays = 20000;
  int lost = 0;
  int early = 0;
  double early_distance_sum = 0.0;
  for (int i = 0; i < kRays; ++i) {
    const SmokeOutcome o = field.decide(kAlongX, 30.0f, 0, rng);
    EXPECT_NEAR(o.optical_depth, 1.2, 1e-9);
    if (o.fate == SmokeFate::kLost) ++lost;
    if (o.fate == SmokeFate::kEarlyReturn) {
      ++early;
      early_distance_sum += o.distance;
      EXPECT_GE(o.distance, 8.0f);
      EXPECT_LE(o.distance, 12.0f);
      EXPECT_GE(o.reflectivity, 1);
      EXPECT_LE(o.reflectivity, 8);
    }
  }
  const double tau = 1.2;
  const double p = 1.0 - std::exp(-tau);
  const double stopped = static_cast<double>(lost + early) / kRays;
  EXPECT_NEAR(stopped, p, 4.0 * std::sqrt(p * (1.0 - p) / kRays));  // 4 sigma, binomial
  const double stops = lost + early;
  const double share = early / stops;
  EXPECT_NEAR(share, 0.4, 4.0 * std::sqrt(0.4 * 0.6 / stops));
  // Where they return: tau* is Exp(1) truncated to [0, tau], whose mean is
  // 1 - tau e^-tau / (1 - e^-tau); the distance is 8 m + tau* / k.
  const double mean_depth = 1.0 - tau * std::exp(-tau) / p;
  const double expected_distance = 8.0 + mean_depth / 0.3;
  // The distance spread is below the 4 m chord / sqrt(12); 4 standard errors of the mean.
  EXPECT_NEAR(early_distance_sum / early, expected_distance, 4.0 * 1.16 / std::sqrt(early));
}

TEST(SmokeField, SameSeedSameOutcomes) {
  const SmokeField field = one_plume();
  std::mt19937_64 a(7);
  std::mt19937_64 b(7);
  for (int i = 0; i < 1000; ++i) {
    const SmokeOutcome x = field.decide(kAlongX, 30.0f, 0, a);
    const SmokeOutcome y = field.decide(kAlongX, 30.0f, 0, b);
    ASSERT_EQ(x.fate, y.fate);
    ASSERT_EQ(x.distance, y.distance);
    ASSERT_EQ(x.reflectivity, y.reflectivity);
  }
}

TEST(SmokeField, ClearRaysDrawNothing) {
  const SmokeField field = one_plume();
  std::mt19937_64 rng(3);
  const std::mt19937_64 before = rng;
  // The surface is in front of the plume, the ray misses it, or the smoke has not started.
  EXPECT_EQ(field.decide(kAlongX, 7.0f, 0, rng).fate, SmokeFate::kClear);
  const Ray away{{0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
  EXPECT_EQ(field.decide(away, 30.0f, 0, rng).fate, SmokeFate::kClear);
  EXPECT_EQ(field.decide(kAlongX, 30.0f, -200 * kSec, rng).fate, SmokeFate::kClear);
  EXPECT_EQ(SmokeField{}.decide(kAlongX, 30.0f, 0, rng).fate, SmokeFate::kClear);
  EXPECT_EQ(rng, before);
}

TEST(SmokeField, DenseSmokeStopsNearlyEveryRayNearItsEdge) {
  const SmokeField field = one_plume(5.0);  // tau = 20
  std::mt19937_64 rng(11);
  for (int i = 0; i < 1000; ++i) {
    const SmokeOutcome o = field.decide(kAlongX, 30.0f, 0, rng);
    ASSERT_NE(o.fate, SmokeFate::kClear);
    if (o.fate == SmokeFate::kEarlyReturn) {
      EXPECT_LT(o.distance, 10.0f);  // the first 2 m hold tau = 10
    }
  }
}

TEST(SmokeField, EarlyReturnsFollowOverlappingVolumes) {
  // A thin dense slab (box, x in [9, 9.5], k = 2) inside a tenuous sphere (x in [8, 12],
  // k = 0.1): most interactions happen in the slab.
  SmokeVolumeConfig sphere;
  sphere.center = {10.0, 0.0, 0.0};
  sphere.extent = {2.0, 2.0, 2.0};
  sphere.density.start_ns = -100 * kSec;
  sphere.density.hold_s = 1000.0;
  sphere.density.peak_extinction_per_m = 0.1;
  SmokeVolumeConfig slab = sphere;
  slab.shape = PlumeShape::kBox;
  slab.center = {9.25, 0.0, 0.0};
  slab.extent = {0.25, 2.0, 2.0};
  slab.density.peak_extinction_per_m = 2.0;
  SmokeReturnModel all_return;
  all_return.early_return_share = 1.0;
  const SmokeField field({SmokeVolume(sphere), SmokeVolume(slab)}, all_return);
  EXPECT_NEAR(field.optical_depth(kAlongX, 0.0, 30.0, 0), 0.4 + 1.0, 1e-6);
  std::mt19937_64 rng(6);
  int before = 0, slab_hits = 0, after = 0, stopped = 0;
  constexpr int kRays = 20000;
  for (int i = 0; i < kRays; ++i) {
    const SmokeOutcome o = field.decide(kAlongX, 30.0f, 0, rng);
    if (o.fate == SmokeFate::kClear) continue;
    ASSERT_EQ(o.fate, SmokeFate::kEarlyReturn);
    ++stopped;
    if (o.distance < 9.0f)
      ++before;
    else if (o.distance <= 9.5f)
      ++slab_hits;
    else
      ++after;
  }
  // Cumulative depth: 0.1 at the slab, 0.1 + 0.5 * (2 + 0.1) = 1.15 after it, 1.4 at the far
  // edge. The probabilities of a
  // stop in each part are differences of 1 - exp(-depth).
  const auto f = [](double d) { return 1.0 - std::exp(-d); };
  const auto near = [&](int n, double prob) {
    EXPECT_NEAR(static_cast<double>(n) / kRays, prob, 4.0 * std::sqrt(prob * (1 - prob) / kRays));
  };
  near(before, f(0.1));
  near(slab_hits, f(1.15) - f(0.1));
  near(after, f(1.4) - f(1.15));
  near(stopped, f(1.4));
}

TEST(SmokeField, RejectsBadModels) {
  SmokeReturnModel share;
  share.early_return_share = 1.5;
  EXPECT_THROW(SmokeField({}, share), std::invalid_argument);
  SmokeReturnModel reflectivity;
  reflectivity.min_reflectivity = 9;
  EXPECT_THROW(SmokeField({}, reflectivity), std::invalid_argument);
  std::vector<SmokeVolume> many(SmokeField::kMaxVolumes + 1, SmokeVolume(SmokeVolumeConfig{}));
  EXPECT_THROW(SmokeField{many}, std::invalid_argument);
}

TEST(ScanSmokeCounts, DegradedAboveThirtyPercentOfSurfaceRays) {
  ScanSmokeCounts counts;
  EXPECT_FALSE(counts.degraded());  // nothing seen, nothing degraded
  for (int i = 0; i < 70; ++i) counts.count(true, SmokeFate::kClear);
  for (int i = 0; i < 20; ++i) counts.count(true, SmokeFate::kLost);
  for (int i = 0; i < 10; ++i) counts.count(true, SmokeFate::kEarlyReturn);
  for (int i = 0; i < 500; ++i) counts.count(false, SmokeFate::kLost);  // sky: not counted
  EXPECT_EQ(counts.surface_rays, 100u);
  EXPECT_EQ(counts.lost, 20u);
  EXPECT_EQ(counts.early_returns, 10u);
  EXPECT_DOUBLE_EQ(counts.affected_fraction(), 0.3);
  EXPECT_FALSE(counts.degraded());              // exactly 30 %: not more than
  counts.count(true, SmokeFate::kEarlyReturn);  // 31 of 101
  EXPECT_TRUE(counts.degraded());
  const ScanSmokeCounts constructed{1000, 250, 49};  // 29.9 %
  EXPECT_FALSE(constructed.degraded());
  EXPECT_TRUE(constructed.degraded(25));
}

}  // namespace
}  // namespace lrodom::sim
