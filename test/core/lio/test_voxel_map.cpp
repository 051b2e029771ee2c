// The local map against independent truth: voxel keys worked out by hand (negative coordinates,
// boundaries), the spacing, full-voxel and full-map policies and eviction on hand-placed points,
// kNN against brute force over random and lattice clouds (ties included), and the hash table
// against a std::map model through thousands of inserts and evictions in a table small enough
// that keys collide all the time.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "core/lio/voxel_key.hpp"
#include "core/lio/voxel_map.hpp"
#include "core/lio/voxel_table.hpp"

namespace {

using lrodom::core::MapNeighbour;
using lrodom::core::VoxelKey;
using lrodom::core::VoxelMap;
using lrodom::core::VoxelMapConfig;
using lrodom::core::VoxelTable;
using V3 = Eigen::Vector3f;

VoxelKey key_at(const V3& p, float inv_size) {
  VoxelKey k{99, 99, 99};
  EXPECT_TRUE(lrodom::core::voxel_key_of(p, inv_size, k));
  return k;
}

bool same_key(const VoxelKey& a, std::int32_t x, std::int32_t y, std::int32_t z) {
  return a.x == x && a.y == y && a.z == z;
}

// ---- Voxel keys ----

TEST(VoxelKey, HalfMetreVoxelsByHand) {
  const float inv = 2.0f;  // 0.5 m voxels
  EXPECT_TRUE(same_key(key_at({0.0f, -0.0f, 0.25f}, inv), 0, 0, 0));
  // Just below zero is voxel -1; -0.5 is the lower boundary of voxel -1, so still in it.
  EXPECT_TRUE(same_key(key_at({-0.01f, -0.5f, -1e-30f}, inv), -1, -1, -1));
  EXPECT_TRUE(same_key(key_at({-0.50000006f, -1.0f, -1.2f}, inv), -2, -2, -3));
  // A boundary belongs to the voxel above it.
  EXPECT_TRUE(same_key(key_at({0.49999997f, 0.5f, 1.0f}, inv), 0, 1, 2));
  EXPECT_TRUE(same_key(key_at({-7.25f, 7.25f, -100.0f}, inv), -15, 14, -200));
}

TEST(VoxelKey, OtherSizesByHand) {
  EXPECT_TRUE(same_key(key_at({-0.5f, 2.5f, -3.0f}, 1.0f), -1, 2, -3));
  // 0.3 m voxels, away from boundaries: 0.45 / 0.3 = 1.5, -0.45 / 0.3 = -1.5, 10 / 0.3 = 33.3.
  EXPECT_TRUE(same_key(key_at({0.45f, -0.45f, 10.0f}, 1.0f / 0.3f), 1, -2, 33));
}

TEST(VoxelKey, RejectsNonFiniteAndOutOfRange) {
  const float inv = 2.0f;
  VoxelKey k{7, 8, 9};
  EXPECT_FALSE(lrodom::core::voxel_key_of({std::nanf(""), 0.0f, 0.0f}, inv, k));
  EXPECT_FALSE(
      lrodom::core::voxel_key_of({0.0f, std::numeric_limits<float>::infinity(), 0.0f}, inv, k));
  EXPECT_FALSE(lrodom::core::voxel_key_of({0.0f, 0.0f, -5.4e8f}, inv, k));  // index -1.08e9
  EXPECT_TRUE(same_key(k, 7, 8, 9));                                        // untouched
  EXPECT_TRUE(lrodom::core::voxel_key_of({0.0f, 0.0f, -2.6e8f}, inv, k));
  EXPECT_EQ(k.z, -520000000);
}

// ---- The hash table ----

// Keys along x that share one home slot in a table of 2^bits slots.
std::vector<VoxelKey> keys_with_home(std::uint32_t home, unsigned bits, std::size_t n) {
  std::vector<VoxelKey> keys;
  for (std::int32_t i = 0; keys.size() < n; ++i) {
    const VoxelKey k{i, -i, 3};
    if (lrodom::core::voxel_home_slot(k, bits) == home) keys.push_back(k);
  }
  return keys;
}

TEST(VoxelTable, BackwardShiftKeepsEveryOtherKeyReachable) {
  VoxelTable table(4);  // 8 slots
  ASSERT_EQ(table.slot_count(), 8u);
  const unsigned bits = table.slot_bits();
  // Three keys with home 6 and one with home 7: they fill 6, 7, 0 and 1 (the run wraps).
  const auto six = keys_with_home(6, bits, 3);
  const auto seven = keys_with_home(7, bits, 1);
  const VoxelKey keys[] = {six[0], six[1], six[2], seven[0]};
  for (std::uint32_t i = 0; i < 4; ++i) {
    const auto r = table.insert(keys[i], 10 + i);
    EXPECT_TRUE(r.added);
    EXPECT_EQ(r.value, 10 + i);
  }
  // Full: a fifth key is refused, a present one still answers.
  EXPECT_EQ(table.insert(VoxelKey{1000, 0, 0}, 99).value, VoxelTable::kNone);
  EXPECT_FALSE(table.insert(keys[2], 99).added);
  EXPECT_EQ(table.insert(keys[2], 99).value, 12u);
  // Erasing the head of the run moves every later entry back; all stay reachable.
  EXPECT_TRUE(table.erase(keys[0]));
  EXPECT_FALSE(table.erase(keys[0]));
  EXPECT_EQ(table.find(keys[0]), VoxelTable::kNone);
  for (std::uint32_t i = 1; i < 4; ++i) EXPECT_EQ(table.find(keys[i]), 10 + i);
  EXPECT_EQ(table.size(), 3u);
  // The middle, then the rest, each time the others still found.
  EXPECT_TRUE(table.erase(keys[2]));
  EXPECT_EQ(table.find(keys[1]), 11u);
  EXPECT_EQ(table.find(keys[3]), 13u);
  EXPECT_TRUE(table.assign(keys[3], 42));
  EXPECT_FALSE(table.assign(keys[2], 42));
  EXPECT_EQ(table.find(keys[3]), 42u);
  table.clear();
  EXPECT_EQ(table.size(), 0u);
  for (const VoxelKey& k : keys) EXPECT_EQ(table.find(k), VoxelTable::kNone);
}

TEST(VoxelTable, RejectsCapacityOutOfRange) {
  EXPECT_THROW(VoxelTable(0), std::invalid_argument);
  EXPECT_THROW(VoxelTable(VoxelTable::kMaxCapacity + 1), std::invalid_argument);
}

// ---- Configuration ----

void expect_rejected(const VoxelMapConfig& c, const std::string& prefix) {
  try {
    VoxelMap map(c);
    ADD_FAILURE() << "accepted a bad " << prefix;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

TEST(VoxelMapConfig, EachBadKeyIsNamed) {
  VoxelMapConfig c;
  c.voxel_size_m = 0.0f;
  expect_rejected(c, "voxel_map.voxel_size_m: 0 ");
  c = {};
  c.voxel_size_m = std::nanf("");
  expect_rejected(c, "voxel_map.voxel_size_m: ");
  c = {};
  c.max_voxels = 0;
  expect_rejected(c, "voxel_map.max_voxels: 0 ");
  c = {};
  c.points_per_voxel = 256;
  expect_rejected(c, "voxel_map.points_per_voxel: 256 ");
  c = {};
  c.min_point_spacing_m = 1.5f;  // more than the 1 m voxel
  expect_rejected(c, "voxel_map.min_point_spacing_m: 1.5 ");
  c = {};
  c.min_point_spacing_m = -0.1f;
  expect_rejected(c, "voxel_map.min_point_spacing_m: -0.1 ");
  c = {};
  c.max_distance_m = std::numeric_limits<float>::infinity();
  expect_rejected(c, "voxel_map.max_distance_m: inf ");
  c = {};
  c.sweep_travel_m = -1.0f;
  expect_rejected(c, "voxel_map.sweep_travel_m: -1 ");
  c = {};
  c.knn_reach_voxels = 4;
  expect_rejected(c, "voxel_map.knn_reach_voxels: 4 ");
}

TEST(VoxelMapConfig, DefaultsAreValidAndSizeTheTable) {
  const VoxelMapConfig c;
  EXPECT_NO_THROW(lrodom::core::validate(c));
  VoxelMapConfig small;
  small.max_voxels = 1000;
  const VoxelMap map(small);
  EXPECT_EQ(map.slot_count(), 2048u);
  EXPECT_EQ(map.voxel_count(), 0u);
  EXPECT_EQ(map.point_count(), 0u);
}

// ---- Insertion policies ----

VoxelMapConfig small_config() {
  VoxelMapConfig c;
  c.max_voxels = 64;
  return c;
}

std::vector<V3> points_of(const VoxelMap& map, const V3& in_voxel) {
  VoxelKey k;
  EXPECT_TRUE(map.key_of(in_voxel, k));
  const auto pts = map.voxel_points(k);
  return {pts.begin(), pts.end()};
}

TEST(VoxelMapInsert, SpacingRuleWithinAVoxel) {
  VoxelMapConfig c = small_config();
  c.min_point_spacing_m = 0.5f;
  VoxelMap map(c);
  const std::vector<V3> in = {
      {0.125f, 0.125f, 0.125f}, {0.5f, 0.125f, 0.125f},  // 0.375 from the first: too close
      {0.625f, 0.125f, 0.125f},                          // exactly 0.5 from the first: kept
      {0.375f, 0.5f, 0.125f},                            // 0.45 from the first: too close
      {0.125f, 0.625f, 0.125f},                          // 0.5 and 0.71 away: kept
      {1.0f, 0.125f, 0.125f},  // 0.375 from a kept point, but in voxel (1, 0, 0): kept
  };
  const auto s = map.insert(in);
  EXPECT_EQ(s.inserted, 4u);
  EXPECT_EQ(s.rejected_too_close, 2u);
  EXPECT_EQ(s.rejected_voxel_full + s.rejected_map_full + s.rejected_invalid, 0u);
  EXPECT_EQ(s.voxels_created, 2u);
  EXPECT_EQ(points_of(map, in[0]), (std::vector<V3>{in[0], in[2], in[4]}));
  EXPECT_EQ(points_of(map, in[5]), (std::vector<V3>{in[5]}));
  EXPECT_EQ(map.point_count(), 4u);
  EXPECT_EQ(map.voxel_count(), 2u);
  // Later scans are held to the same rule against what is stored.
  const std::vector<V3> again = {{0.125f, 0.125f, 0.3f}, {0.125f, 0.125f, 0.875f}};
  const auto s2 = map.insert(again);
  EXPECT_EQ(s2.rejected_too_close, 1u);
  EXPECT_EQ(s2.inserted, 1u);
  EXPECT_EQ(s2.voxels_created, 0u);
}

TEST(VoxelMapInsert, FullVoxelRefusesOnlyPointsTheSpacingWouldKeep) {
  VoxelMapConfig c = small_config();
  c.points_per_voxel = 2;
  c.min_point_spacing_m = 0.25f;
  VoxelMap map(c);
  const std::vector<V3> in = {
      {0.1f, 0.1f, 0.1f},          {0.9f, 0.1f, 0.1f},
      {0.5f, 0.9f, 0.5f},  // far from both: the voxel is full
      {0.1f, 0.2f, 0.1f},  // 0.1 from the first: too close, whatever the fullness
      {std::nanf(""), 0.0f, 0.0f},
  };
  const auto s = map.insert(in);
  EXPECT_EQ(s.inserted, 2u);
  EXPECT_EQ(s.rejected_voxel_full, 1u);
  EXPECT_EQ(s.rejected_too_close, 1u);
  EXPECT_EQ(s.rejected_invalid, 1u);
  EXPECT_EQ(points_of(map, in[0]), (std::vector<V3>{in[0], in[1]}));
}

TEST(VoxelMapInsert, FullMapRefusesNewVoxelsUntilEvictionFreesRoom) {
  VoxelMapConfig c;
  c.max_voxels = 3;
  c.min_point_spacing_m = 0.0f;
  c.max_distance_m = 5.0f;
  c.sweep_travel_m = 100.0f;  // sweeps only when forced
  VoxelMap map(c);
  const std::vector<V3> abc = {{0.5f, 0.5f, 0.5f}, {1.5f, 0.5f, 0.5f}, {2.5f, 0.5f, 0.5f}};
  EXPECT_EQ(map.insert(abc).voxels_created, 3u);
  EXPECT_TRUE(map.evict_far_from(V3::Zero()).swept);  // the first call always sweeps
  const std::vector<V3> d_and_a = {{3.5f, 0.5f, 0.5f}, {0.25f, 0.25f, 0.25f}};
  auto s = map.insert(d_and_a);
  EXPECT_EQ(s.rejected_map_full, 1u);  // d needs a fourth voxel
  EXPECT_EQ(s.inserted, 1u);           // a's voxel exists
  EXPECT_EQ(map.voxel_count(), 3u);
  EXPECT_TRUE(points_of(map, d_and_a[0]).empty());
  // The refusal forces the next sweep although the vehicle has not moved; nothing is far.
  auto e = map.evict_far_from(V3::Zero());
  EXPECT_TRUE(e.swept);
  EXPECT_EQ(e.voxels_evicted, 0u);
  EXPECT_FALSE(map.evict_far_from(V3::Zero()).swept);
  // Refused again, then the vehicle 7 m along x: A (6.5 m) and B (5.5 m) go, C (4.5 m) stays.
  EXPECT_EQ(map.insert(d_and_a).rejected_map_full, 1u);
  e = map.evict_far_from(V3{7.0f, 0.5f, 0.5f});
  EXPECT_TRUE(e.swept);
  EXPECT_EQ(e.voxels_evicted, 2u);
  EXPECT_EQ(e.points_evicted, 4u);
  s = map.insert(d_and_a);
  EXPECT_EQ(s.rejected_map_full, 0u);
  EXPECT_EQ(s.voxels_created, 2u);
  EXPECT_EQ(map.voxel_count(), 3u);
  EXPECT_EQ(map.point_count(), 3u);
}

// ---- Eviction ----

TEST(VoxelMapEvict, ByDistanceOfTheVoxelCentre) {
  VoxelMapConfig c = small_config();
  c.max_distance_m = 10.5f;
  c.sweep_travel_m = 0.0f;
  c.min_point_spacing_m = 0.0f;
  VoxelMap map(c);
  const V3 position{0.0f, 0.5f, 0.5f};
  const std::vector<V3> kept = {
      {10.99f, 0.5f, 0.5f},   // 10.99 m away, but its voxel's centre is exactly 10.5 m
      {-10.5f, 0.5f, 0.5f},   // voxel -11, centre 10.5 m
      {0.5f, 10.5f, 0.5f},    // centre (0.5, 10.5, 0.5): 10.01 m
      {0.5f, 10.5f, 3.5f},    // 10.45 m
      {0.0f, 0.5f, 0.5f},     // at the vehicle
      {0.75f, 0.75f, 0.75f},  // a second point in the same voxel
  };
  const std::vector<V3> evicted = {
      {11.0f, 0.5f, 0.5f},  // voxel 11, centre 11.5 m
      {0.5f, 10.5f, 4.5f},  // 10.78 m
      {0.5f, 10.5f, 4.0f},  // the same voxel
  };
  map.insert(kept);
  map.insert(evicted);
  EXPECT_EQ(map.voxel_count(), 7u);
  const auto e = map.evict_far_from(position);
  EXPECT_TRUE(e.swept);
  EXPECT_EQ(e.voxels_evicted, 2u);
  EXPECT_EQ(e.points_evicted, 3u);
  EXPECT_EQ(map.voxel_count(), 5u);
  EXPECT_EQ(map.point_count(), 6u);
  for (const V3& p : evicted) EXPECT_TRUE(points_of(map, p).empty());
  // The survivors keep their points (the dense store moved some of them).
  EXPECT_EQ(points_of(map, kept[0]), (std::vector<V3>{kept[0]}));
  EXPECT_EQ(points_of(map, kept[3]), (std::vector<V3>{kept[3]}));
  EXPECT_EQ(points_of(map, kept[4]), (std::vector<V3>{kept[4], kept[5]}));
  MapNeighbour out[2];
  ASSERT_EQ(map.knn(kept[1], 2, 0.1f, out), 1u);
  EXPECT_EQ(out[0].point, kept[1]);
}

TEST(VoxelMapEvict, SweepsOnlyAfterTravel) {
  VoxelMapConfig c = small_config();
  c.max_distance_m = 2.0f;
  c.sweep_travel_m = 5.0f;
  VoxelMap map(c);
  const std::vector<V3> one = {{0.5f, 0.5f, 0.5f}};
  map.insert(one);
  EXPECT_TRUE(map.evict_far_from(V3::Zero()).swept);
  EXPECT_EQ(map.voxel_count(), 1u);
  // Beyond max_distance now, but no sweep is due until 5 m from the last sweep.
  EXPECT_FALSE(map.evict_far_from(V3{3.0f, 0.0f, 0.0f}).swept);
  EXPECT_FALSE(map.evict_far_from(V3{0.0f, 4.99f, 0.0f}).swept);
  EXPECT_EQ(map.voxel_count(), 1u);
  EXPECT_FALSE(map.evict_far_from(V3{std::nanf(""), 0.0f, 0.0f}).swept);
  const auto e = map.evict_far_from(V3{0.0f, 0.0f, 5.0f});
  EXPECT_TRUE(e.swept);
  EXPECT_EQ(e.voxels_evicted, 1u);
  EXPECT_FALSE(map.evict_far_from(V3{0.0f, 0.0f, 7.0f}).swept);  // 2 m from the last sweep
  EXPECT_EQ(map.voxel_count(), 0u);
}

// ---- kNN against brute force ----

bool before(const MapNeighbour& a, const MapNeighbour& b) {
  if (a.distance_sq != b.distance_sq) return a.distance_sq < b.distance_sq;
  return std::tie(a.point.x(), a.point.y(), a.point.z()) <
         std::tie(b.point.x(), b.point.y(), b.point.z());
}

// The k nearest of `cloud` within max_distance (inclusive), sorted by (distance, x, y, z); with
// reach >= 0, only points whose voxel is within reach voxels of the query's on every axis.
std::vector<MapNeighbour> brute_knn(const std::vector<V3>& cloud, const V3& q, std::size_t k,
                                    float max_distance, float voxel, int reach) {
  std::vector<MapNeighbour> all;
  const auto cell = [voxel](float v) { return static_cast<int>(std::floor(v / voxel)); };
  for (const V3& p : cloud) {
    const float d = (p - q).squaredNorm();
    if (d > max_distance * max_distance) continue;
    if (reach >= 0) {
      bool inside = true;
      for (int a = 0; a < 3; ++a) inside = inside && std::abs(cell(p[a]) - cell(q[a])) <= reach;
      if (!inside) continue;
    }
    all.push_back(MapNeighbour{p, d});
  }
  const std::size_t n = std::min(k, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end(), before);
  all.resize(n);
  return all;
}

void expect_same(const std::vector<MapNeighbour>& truth, const MapNeighbour* got, std::size_t n,
                 const V3& q) {
  ASSERT_EQ(n, truth.size()) << "query " << q.transpose();
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(got[i].point, truth[i].point) << "query " << q.transpose() << " rank " << i;
    EXPECT_EQ(got[i].distance_sq, truth[i].distance_sq);
  }
}

struct KnnCase {
  float voxel;  // powers of two, so the brute force's floor(v / voxel) is the map's key exactly
  int reach;
  std::size_t k;
  float max_distance;
};

// Names the case in test listings (and so in ctest), instead of its bytes.
void PrintTo(const KnnCase& c, std::ostream* os) {
  *os << "voxel" << c.voxel << "_reach" << c.reach << "_k" << c.k << "_max" << c.max_distance;
}

class VoxelMapKnn : public ::testing::TestWithParam<KnnCase> {};

TEST_P(VoxelMapKnn, MatchesBruteForceOnRandomClouds) {
  const KnnCase kc = GetParam();
  VoxelMapConfig c;
  c.voxel_size_m = kc.voxel;
  c.knn_reach_voxels = kc.reach;
  c.max_voxels = 50000;
  c.points_per_voxel = 255;
  c.min_point_spacing_m = 0.0f;  // keep every point: the cloud is the map
  VoxelMap map(c);
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-6.0f, 6.0f);
  std::normal_distribution<float> noise(0.0f, 0.03f);
  std::vector<V3> cloud;
  for (int i = 0; i < 4000; ++i) cloud.emplace_back(u(rng), u(rng), u(rng));
  // And surfaces, as a real map has: a floor and a wall, with range noise.
  for (int i = 0; i < 4000; ++i) cloud.emplace_back(u(rng), u(rng), -2.0f + noise(rng));
  for (int i = 0; i < 2000; ++i) cloud.emplace_back(3.0f + noise(rng), u(rng), u(rng));
  ASSERT_EQ(map.insert(cloud).inserted, cloud.size());

  std::uniform_real_distribution<float> uq(-7.0f, 7.0f);
  std::vector<MapNeighbour> out(kc.k);
  std::size_t found = 0;
  for (int i = 0; i < 1500; ++i) {
    // Half the queries near the surfaces, where the odometry's are.
    V3 q{uq(rng), uq(rng), uq(rng)};
    if (i % 2 == 1) q.z() = -2.0f + 0.1f * noise(rng);
    const std::size_t n = map.knn(q, kc.k, kc.max_distance, out);
    found += n;
    expect_same(brute_knn(cloud, q, kc.k, kc.max_distance, kc.voxel, kc.reach), out.data(), n, q);
    // The guarantee stated to the filter: every point within reach voxels' size of the query is
    // seen, so the answer agrees with a brute force over the whole map up to that distance.
    const auto global = brute_knn(cloud, q, kc.k, kc.max_distance, kc.voxel, -1);
    const float sure = static_cast<float>(kc.reach) * kc.voxel;
    for (std::size_t r = 0; r < global.size() && global[r].distance_sq < sure * sure; ++r) {
      ASSERT_LT(r, n);
      EXPECT_EQ(out[r].point, global[r].point);
    }
  }
  EXPECT_GE(found, 1500u);  // a neighbour per query on average: the test did compare answers
}

INSTANTIATE_TEST_SUITE_P(Cases, VoxelMapKnn,
                         ::testing::Values(KnnCase{1.0f, 1, 5, 2.2360680f},
                                           KnnCase{1.0f, 1, 1, 100.0f}, KnnCase{0.5f, 2, 10, 1.0f},
                                           KnnCase{0.25f, 3, 20, 0.5f}, KnnCase{2.0f, 1, 5, 0.3f}));

TEST(VoxelMapKnnTies, LatticeTiesComeOutInCoordinateOrder) {
  VoxelMapConfig c;
  c.max_voxels = 1000;
  c.points_per_voxel = 64;
  c.min_point_spacing_m = 0.0f;
  VoxelMap map(c);
  // A 0.25 m lattice over [-2, 2)^3: every coordinate and distance is exact in float, and a
  // query on the lattice has 6 neighbours at 0.25 m, 12 at 0.354 m, ...
  std::vector<V3> cloud;
  for (float x = -2.0f; x < 2.0f; x += 0.25f) {
    for (float y = -2.0f; y < 2.0f; y += 0.25f) {
      for (float z = -2.0f; z < 2.0f; z += 0.25f) cloud.emplace_back(x, y, z);
    }
  }
  // Inserted in a shuffled order, so storage order says nothing about the expected order.
  std::mt19937 rng(5);
  std::vector<V3> shuffled = cloud;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  ASSERT_EQ(map.insert(shuffled).inserted, cloud.size());
  MapNeighbour out[27];
  const V3 q{0.25f, -0.5f, 0.75f};
  ASSERT_EQ(map.knn(q, 27, 1.0f, out), 27u);
  EXPECT_EQ(out[0].point, q);
  EXPECT_EQ(out[0].distance_sq, 0.0f);
  // The six at 0.25 m, by x, then y, then z.
  const V3 six[] = {{0.0f, -0.5f, 0.75f}, {0.25f, -0.75f, 0.75f}, {0.25f, -0.5f, 0.5f},
                    {0.25f, -0.5f, 1.0f}, {0.25f, -0.25f, 0.75f}, {0.5f, -0.5f, 0.75f}};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(out[1 + i].point, six[i]);
    EXPECT_EQ(out[1 + i].distance_sq, 0.0625f);
  }
  // Queries between lattice points (equidistant from 8) and on it, against brute force.
  for (int i = 0; i < 300; ++i) {
    std::uniform_int_distribution<int> u(-9, 8);
    const V3 p{0.125f * static_cast<float>(u(rng)), 0.125f * static_cast<float>(u(rng)),
               0.125f * static_cast<float>(u(rng))};
    const std::size_t n = map.knn(p, 27, 2.0f, out);
    expect_same(brute_knn(cloud, p, 27, 2.0f, 1.0f, 1), out, n, p);
  }
}

TEST(VoxelMapKnnEdges, DegenerateArguments) {
  VoxelMap map(small_config());
  MapNeighbour out[5];
  EXPECT_EQ(map.knn(V3::Zero(), 5, 1.0f, out), 0u);  // empty map
  const std::vector<V3> pts = {{0.1f, 0.1f, 0.1f}, {0.9f, 0.9f, 0.9f}, {1.5f, 0.1f, 0.1f}};
  map.insert(pts);
  EXPECT_EQ(map.knn(V3::Zero(), 0, 1.0f, out), 0u);
  EXPECT_EQ(map.knn(V3{std::nanf(""), 0.0f, 0.0f}, 5, 1.0f, out), 0u);
  EXPECT_EQ(map.knn(V3::Zero(), 5, -1.0f, out), 0u);
  EXPECT_EQ(map.knn(V3::Zero(), 5, std::nanf(""), out), 0u);
  // Only a coincident point is within distance 0.
  ASSERT_EQ(map.knn(pts[1], 5, 0.0f, out), 1u);
  EXPECT_EQ(out[0].point, pts[1]);
  // The span bounds k.
  ASSERT_EQ(map.knn(V3::Zero(), 5, std::numeric_limits<float>::infinity(),
                    std::span<MapNeighbour>(out, 2)),
            2u);
  EXPECT_EQ(out[0].point, pts[0]);
  EXPECT_EQ(out[1].point, pts[2]);  // 1.51 m, before the 1.56 m of pts[1]
  EXPECT_EQ(map.knn(V3::Zero(), 5, 10.0f, out), 3u);
}

TEST(VoxelMapKnnEdges, RoundingAtAVoxelBoundaryNeverHidesANearerPoint) {
  // With 0.3 m voxels, floor(x / 0.3) in float puts some x just below a voxel's computed lower
  // corner i * 0.3f into voxel i. Such a point p, a query q 1 cm below it in voxel i - 1 and a
  // decoy r in q's voxel a hair farther than p: the box of p's voxel is then farther than r,
  // and only the pruning pad keeps the query from skipping it and answering r.
  VoxelMapConfig c = small_config();
  c.voxel_size_m = 0.3f;
  c.min_point_spacing_m = 0.0f;
  VoxelMap map(c);
  V3 p;
  float lo = 0.0f;
  bool found = false;
  for (int i = 3000; i < 6000 && !found; ++i) {
    lo = static_cast<float>(i) * 0.3f;
    p = V3{std::nextafter(lo, 0.0f), 0.05f, 0.05f};
    VoxelKey k;
    found = map.key_of(p, k) && k.x == i;
  }
  ASSERT_TRUE(found);
  const V3 q{p.x() - 0.01f, 0.05f, 0.05f};
  const float d_p = (p - q).norm();
  const float gap = lo - q.x();
  const V3 r{q.x(), 0.05f + 0.5f * (d_p + gap), 0.05f};
  VoxelKey kq;
  VoxelKey kr;
  ASSERT_TRUE(map.key_of(q, kq) && map.key_of(r, kr));
  ASSERT_EQ(kq, kr);
  ASSERT_LT((p - q).squaredNorm(), (r - q).squaredNorm());
  ASSERT_LT((r - q).squaredNorm(), gap * gap);
  const std::vector<V3> pts = {p, r};
  ASSERT_EQ(map.insert(pts).inserted, 2u);
  MapNeighbour out[1];
  ASSERT_EQ(map.knn(q, 1, 1.0f, out), 1u);
  EXPECT_EQ(out[0].point, p);
}

// ---- Collisions: the map against a std::map model ----

using Key3 = std::tuple<int, int, int>;

// The same policies written the obvious way: an ordered map of voxels, no hashing.
struct ModelMap {
  VoxelMapConfig c;
  std::map<Key3, std::vector<V3>> voxels;

  Key3 key(const V3& p) const {
    const auto f = [this](float v) { return static_cast<int>(std::floor(v / c.voxel_size_m)); };
    return {f(p.x()), f(p.y()), f(p.z())};
  }
  lrodom::core::MapInsertStats insert(const std::vector<V3>& pts) {
    lrodom::core::MapInsertStats s;
    for (const V3& p : pts) {
      auto it = voxels.find(key(p));
      if (it == voxels.end()) {
        if (voxels.size() == c.max_voxels) {
          ++s.rejected_map_full;
          continue;
        }
        it = voxels.emplace(key(p), std::vector<V3>{}).first;
        ++s.voxels_created;
      }
      auto& v = it->second;
      const float sp_sq = c.min_point_spacing_m * c.min_point_spacing_m;
      if (std::any_of(v.begin(), v.end(),
                      [&](const V3& q) { return (q - p).squaredNorm() < sp_sq; })) {
        ++s.rejected_too_close;
      } else if (v.size() == c.points_per_voxel) {
        ++s.rejected_voxel_full;
      } else {
        v.push_back(p);
        ++s.inserted;
      }
    }
    return s;
  }
  std::uint32_t evict(const V3& position) {
    std::uint32_t n = 0;
    for (auto it = voxels.begin(); it != voxels.end();) {
      const auto [x, y, z] = it->first;
      const V3 centre = (V3(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)) +
                         V3::Constant(0.5f)) *
                        c.voxel_size_m;
      if ((centre - position).squaredNorm() > c.max_distance_m * c.max_distance_m) {
        it = voxels.erase(it);
        ++n;
      } else {
        ++it;
      }
    }
    return n;
  }
  std::vector<V3> all() const {
    std::vector<V3> out;
    for (const auto& [k, v] : voxels) out.insert(out.end(), v.begin(), v.end());
    return out;
  }
};

TEST(VoxelMapCollisions, SmallTableAgreesWithModelThroughInsertsAndEvictions) {
  VoxelMapConfig c;
  c.voxel_size_m = 1.0f;
  c.max_voxels = 12;  // 32 slots for a map that is nearly always full: long probe runs
  c.points_per_voxel = 4;
  c.min_point_spacing_m = 0.375f;
  c.max_distance_m = 2.5f;
  c.sweep_travel_m = 0.0f;
  VoxelMap map(c);
  ModelMap model{c, {}};
  const unsigned bits = static_cast<unsigned>(std::countr_zero(map.slot_count()));
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> step(-0.7f, 0.7f);
  std::uniform_real_distribution<float> around(-3.0f, 3.0f);
  V3 vehicle = V3::Zero();
  std::size_t shared_home_steps = 0;
  std::size_t evictions = 0;
  std::size_t refusals = 0;
  for (int it = 0; it < 3000; ++it) {
    vehicle += V3{step(rng), step(rng), 0.3f * step(rng)};
    vehicle = vehicle.cwiseMax(V3::Constant(-4.0f)).cwiseMin(V3::Constant(4.0f));
    std::vector<V3> batch;
    const int n = 1 + static_cast<int>(rng() % 8);
    for (int i = 0; i < n; ++i)
      batch.push_back(vehicle + V3{around(rng), around(rng), around(rng)});
    const auto got = map.insert(batch);
    const auto want = model.insert(batch);
    ASSERT_EQ(got.inserted, want.inserted) << "step " << it;
    ASSERT_EQ(got.rejected_too_close, want.rejected_too_close);
    ASSERT_EQ(got.rejected_voxel_full, want.rejected_voxel_full);
    ASSERT_EQ(got.rejected_map_full, want.rejected_map_full);
    ASSERT_EQ(got.voxels_created, want.voxels_created);
    refusals += got.rejected_map_full;
    const auto e = map.evict_far_from(vehicle);
    ASSERT_TRUE(e.swept);
    ASSERT_EQ(e.voxels_evicted, model.evict(vehicle)) << "step " << it;
    evictions += e.voxels_evicted;

    ASSERT_EQ(map.voxel_count(), model.voxels.size());
    std::set<std::uint32_t> homes;
    std::size_t points = 0;
    for (const auto& [k, v] : model.voxels) {
      const VoxelKey key{std::get<0>(k), std::get<1>(k), std::get<2>(k)};
      const auto stored = map.voxel_points(key);
      ASSERT_EQ(std::vector<V3>(stored.begin(), stored.end()), v) << "step " << it;
      homes.insert(lrodom::core::voxel_home_slot(key, bits));
      points += v.size();
    }
    ASSERT_EQ(map.point_count(), points);
    if (homes.size() < model.voxels.size()) ++shared_home_steps;
    // Absent keys stay absent (a lookup never lands on another key's voxel).
    for (int i = 0; i < 4; ++i) {
      const V3 p = vehicle + V3{around(rng), around(rng), around(rng)} * 2.0f;
      VoxelKey k;
      ASSERT_TRUE(map.key_of(p, k));
      if (!model.voxels.count(model.key(p))) {
        ASSERT_TRUE(map.voxel_points(k).empty());
      }
    }
    const auto cloud = model.all();
    MapNeighbour out[5];
    const V3 q = vehicle + V3{around(rng), around(rng), around(rng)} * 0.5f;
    const std::size_t m = map.knn(q, 5, 2.0f, out);
    expect_same(brute_knn(cloud, q, 5, 2.0f, 1.0f, 1), out, m, q);
  }
  // The run did what it is for: keys shared home slots, voxels came and went, the map filled.
  EXPECT_GT(shared_home_steps, 1000u);
  EXPECT_GT(evictions, 1000u);
  EXPECT_GT(refusals, 100u);
}

}  // namespace
