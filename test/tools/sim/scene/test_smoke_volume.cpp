#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tools/sim/scene/smoke_field.hpp"
#include "tools/sim/scene/smoke_volume.hpp"

namespace lrodom::sim {
namespace {

constexpr TimeNs kSec = core::kNsPerSec;

SmokeVolume volume(PlumeShape shape, const Eigen::Vector3d& center, const Eigen::Vector3d& extent,
                   double peak = 0.5) {
  SmokeVolumeConfig c;
  c.shape = shape;
  c.center = center;
  c.extent = extent;
  c.density.start_ns = -100 * kSec;  // fully up and holding around t = 0
  c.density.ramp_up_s = 1.0;
  c.density.hold_s = 1000.0;
  c.density.peak_extinction_per_m = peak;
  return SmokeVolume(c);
}

const Ray kAlongX{{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};

TEST(SmokeVolume, ChordThroughASphere) {
  const SmokeVolume sphere = volume(PlumeShape::kEllipsoid, {10, 0, 0}, {2, 2, 2});
  const auto c = sphere.chord(kAlongX, 0.0, 100.0, 0);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->enter, 8.0, 1e-9);
  EXPECT_NEAR(c->exit, 12.0, 1e-9);
  // Off centre by 1 m: the chord is 2 sqrt(r^2 - 1) = 2 sqrt(3).
  const Ray offset{{0.0f, 1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
  EXPECT_NEAR(sphere.chord(offset, 0.0, 100.0, 0)->length(), 2.0 * std::sqrt(3.0), 1e-6);
  // The segment ends at a surface 10 m away: only [8, 10] counts.
  EXPECT_NEAR(sphere.chord(kAlongX, 0.0, 10.0, 0)->length(), 2.0, 1e-9);
  // A ray starting at the centre: [0, 2].
  const Ray inside{{10.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 1.0f}};
  EXPECT_NEAR(sphere.chord(inside, 0.0, 100.0, 0)->length(), 2.0, 1e-9);
  // Misses: passing 3 m off centre, or a surface before the sphere.
  const Ray wide{{0.0f, 3.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
  EXPECT_FALSE(sphere.chord(wide, 0.0, 100.0, 0));
  EXPECT_FALSE(sphere.chord(kAlongX, 0.0, 7.0, 0));
}

TEST(SmokeVolume, ChordThroughAnEllipsoidFollowsItsRadii) {
  const SmokeVolume e = volume(PlumeShape::kEllipsoid, {0, 0, 0}, {4, 2, 1});
  const Ray from_back{{-10.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
  EXPECT_NEAR(e.chord(from_back, 0.0, 100.0, 0)->length(), 8.0, 1e-6);
  const Ray from_side{{0.0f, -10.0f, 0.0f}, {0.0f, 1.0f, 0.0f}};
  EXPECT_NEAR(e.chord(from_side, 0.0, 100.0, 0)->length(), 4.0, 1e-6);
}

TEST(SmokeVolume, ChordThroughABox) {
  const SmokeVolume box = volume(PlumeShape::kBox, {0, 0, 0}, {1, 2, 3});
  const Ray straight{{-5.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
  const auto c = box.chord(straight, 0.0, 100.0, 0);
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->enter, 4.0, 1e-6);
  EXPECT_NEAR(c->length(), 2.0, 1e-6);
  // At 45 degrees in the xy plane from (-5, -5): x leaves the slab first, y enters it last:
  // inside for t in [4 sqrt 2, 6 sqrt 2], a chord of 2 sqrt 2.
  const float h = static_cast<float>(std::sqrt(0.5));
  const Ray diagonal{{-5.0f, -5.0f, 0.0f}, {h, h, 0.0f}};
  EXPECT_NEAR(box.chord(diagonal, 0.0, 100.0, 0)->length(), 2.0 * std::sqrt(2.0), 1e-5);
  const Ray beside{{-5.0f, 2.5f, 0.0f}, {1.0f, 0.0f, 0.0f}};
  EXPECT_FALSE(box.chord(beside, 0.0, 100.0, 0));
}

TEST(SmokeVolume, TransmissionIsExpOfMinusDensityTimesChord) {
  const SmokeVolume sphere = volume(PlumeShape::kEllipsoid, {10, 0, 0}, {2, 2, 2}, 0.5);
  EXPECT_NEAR(sphere.optical_depth(kAlongX, 0.0, 100.0, 0), 0.5 * 4.0, 1e-9);
  const SmokeField field({sphere});
  EXPECT_NEAR(field.transmission(kAlongX, 0.0, 100.0, 0), std::exp(-2.0), 1e-9);
  EXPECT_NEAR(field.transmission(kAlongX, 0.0, 9.0, 0), std::exp(-0.5), 1e-9);
  // Two overlapping volumes add their optical depths.
  const SmokeVolume box = volume(PlumeShape::kBox, {11, 0, 0}, {1, 1, 1}, 0.25);
  const SmokeField both({sphere, box});
  EXPECT_NEAR(both.optical_depth(kAlongX, 0.0, 100.0, 0), 2.0 + 0.25 * 2.0, 1e-9);
}

TEST(SmokeVolume, DensityRampsUpHoldsAndFades) {
  DensityProfile p;
  p.start_ns = 10 * kSec;
  p.ramp_up_s = 4.0;
  p.hold_s = 6.0;
  p.fade_s = 2.0;
  p.peak_extinction_per_m = 0.8;
  EXPECT_DOUBLE_EQ(p.extinction(9 * kSec), 0.0);
  EXPECT_DOUBLE_EQ(p.extinction(10 * kSec), 0.0);
  EXPECT_NEAR(p.extinction(12 * kSec), 0.4, 1e-12);
  EXPECT_NEAR(p.extinction(14 * kSec), 0.8, 1e-12);
  EXPECT_NEAR(p.extinction(19 * kSec), 0.8, 1e-12);
  EXPECT_NEAR(p.extinction(21 * kSec), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(p.extinction(22 * kSec), 0.0);
  EXPECT_DOUBLE_EQ(p.extinction(30 * kSec), 0.0);
}

TEST(SmokeVolume, CentreDriftsWithTheWind) {
  SmokeVolumeConfig c;
  c.center = {10.0, 0.0, 1.0};
  c.extent = {2.0, 2.0, 2.0};
  c.wind_mps = {1.0, -0.5, 0.0};
  c.density.start_ns = 5 * kSec;
  const SmokeVolume v(c);
  EXPECT_TRUE(v.center(5 * kSec).isApprox(Eigen::Vector3d(10.0, 0.0, 1.0)));
  EXPECT_TRUE(v.center(9 * kSec).isApprox(Eigen::Vector3d(14.0, -2.0, 1.0)));
  EXPECT_TRUE(v.center(3 * kSec).isApprox(Eigen::Vector3d(8.0, 1.0, 1.0)));
  // The chord moves with it: 4 s on, the sphere spans x in [12, 16] along y = -2.
  const Ray ray{{0.0f, -2.0f, 1.0f}, {1.0f, 0.0f, 0.0f}};
  const auto chord = v.chord(ray, 0.0, 100.0, 9 * kSec);
  ASSERT_TRUE(chord);
  EXPECT_NEAR(chord->enter, 12.0, 1e-6);
  EXPECT_NEAR(chord->exit, 16.0, 1e-6);
}

TEST(SmokeVolume, RejectsBadConfigs) {
  SmokeVolumeConfig flat;
  flat.extent.z() = 0.0;
  EXPECT_THROW(SmokeVolume{flat}, std::invalid_argument);
  SmokeVolumeConfig negative;
  negative.density.peak_extinction_per_m = -0.1;
  EXPECT_THROW(SmokeVolume{negative}, std::invalid_argument);
  SmokeVolumeConfig backwards;
  backwards.density.fade_s = -1.0;
  EXPECT_THROW(SmokeVolume{backwards}, std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::sim
