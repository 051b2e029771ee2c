#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "tools/sim/world/world.hpp"

namespace lrodom::sim {
namespace {

constexpr float kMaxRange = 80.0f;

bool nearer(const Hit& a, const Hit& b) {
  return a.distance < b.distance || (a.distance == b.distance && a.primitive_id < b.primitive_id);
}

// Every primitive's crossing, by a plain loop over the whole world: the reference the BVH must
// reproduce exactly.
std::vector<Hit> all_crossings(const World& world, const Ray& ray, float max_range) {
  std::vector<Hit> hits;
  for (std::uint32_t id = 0; id < world.solids().size(); ++id) {
    const Solid& solid = world.solids()[id];
    if (const auto s = intersect(solid.shape, ray, max_range)) {
      hits.push_back({s->distance, s->normal, id, solid.material});
    }
  }
  if (world.ground()) {
    if (const auto s = intersect(world.ground()->surface, ray, max_range)) {
      hits.push_back({s->distance, s->normal, World::kGroundId, world.ground()->material});
    }
  }
  std::sort(hits.begin(), hits.end(), nearer);
  return hits;
}

std::vector<Hit> crossings_to_first_opaque(std::vector<Hit> hits, std::size_t capacity) {
  const auto opaque =
      std::find_if(hits.begin(), hits.end(), [](const Hit& h) { return h.material.opaque(); });
  if (opaque != hits.end()) {
    const float limit = opaque->distance;
    std::erase_if(hits, [&](const Hit& h) { return h.distance > limit; });
  }
  if (hits.size() > capacity) hits.resize(capacity);
  return hits;
}

void expect_same(const Hit& a, const Hit& b) {
  EXPECT_EQ(a.distance, b.distance);
  EXPECT_EQ(a.primitive_id, b.primitive_id);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.material.lidar_reflectivity, b.material.lidar_reflectivity);
}

World random_world(std::mt19937& rng, int count) {
  std::uniform_real_distribution<float> position(-50.0f, 50.0f);
  std::uniform_real_distribution<float> size(0.1f, 8.0f);
  std::uniform_real_distribution<float> angle(-3.14159f, 3.14159f);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_int_distribution<int> kind(0, 2);
  std::vector<Solid> solids;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3f at(position(rng), position(rng), 4.0f * unit(rng));
    Material material{static_cast<std::uint8_t>(i % 256), -10.0f + unit(rng) * 30.0f, 0.0f};
    switch (kind(rng)) {
      case 0:
        solids.push_back({make_box(at, {size(rng), size(rng), size(rng)}, angle(rng)), material});
        break;
      case 1:
        solids.push_back({Cylinder{at, 0.05f + 0.5f * unit(rng), size(rng)}, material});
        break;
      default:
        material.lidar_pass_probability = unit(rng) < 0.7f ? 0.5f : 0.0f;
        solids.push_back(
            {Ellipsoid{at, {0.5f * size(rng), 0.5f * size(rng), 0.5f * size(rng)}}, material});
        break;
    }
  }
  HeightField surface{.base_height = -0.3f,
                      .slope_x = 0.01f,
                      .slope_y = 0.005f,
                      .waves = {{0.2f, 0.15f, 0.05f, 0.0f}, {0.05f, -0.1f, 0.4f, 2.0f}}};
  return World(Ground{std::move(surface), Material{30, -20.0f, 0.0f}}, std::move(solids));
}

Ray random_ray(std::mt19937& rng) {
  std::uniform_real_distribution<float> position(-60.0f, 60.0f);
  std::uniform_real_distribution<float> height(0.0f, 8.0f);
  std::normal_distribution<float> gauss;
  Eigen::Vector3f direction(gauss(rng), gauss(rng), gauss(rng));
  return {{position(rng), position(rng), height(rng)}, direction.normalized()};
}

TEST(World, CastMatchesBruteForceOnARandomWorld) {
  std::mt19937 rng(42);
  const World world = random_world(rng, 400);
  int solid_hits = 0;
  for (int i = 0; i < 5000; ++i) {
    const Ray ray = random_ray(rng);
    const std::vector<Hit> reference = all_crossings(world, ray, kMaxRange);
    const auto hit = world.cast(ray, kMaxRange);
    ASSERT_EQ(hit.has_value(), !reference.empty()) << "ray " << i;
    if (!hit) continue;
    expect_same(*hit, reference.front());
    if (hit->primitive_id != World::kGroundId) ++solid_hits;
  }
  // The comparison means something only if most rays hit solids, not just the ground.
  EXPECT_GT(solid_hits, 1500);
}

TEST(World, CastAllMatchesBruteForceOnARandomWorld) {
  std::mt19937 rng(43);
  const World world = random_world(rng, 400);
  std::array<Hit, 6> buffer{};
  int passed_vegetation = 0;
  for (int i = 0; i < 5000; ++i) {
    const Ray ray = random_ray(rng);
    const std::vector<Hit> reference =
        crossings_to_first_opaque(all_crossings(world, ray, kMaxRange), buffer.size());
    const std::size_t count = world.cast_all(ray, kMaxRange, buffer);
    ASSERT_EQ(count, reference.size()) << "ray " << i;
    for (std::size_t k = 0; k < count; ++k) expect_same(buffer[k], reference[k]);
    if (count > 1) ++passed_vegetation;
  }
  EXPECT_GT(passed_vegetation, 200);
}

TEST(World, CastAllStopsAtTheFirstOpaqueHit) {
  const Material leaves{40, -15.0f, 0.6f};
  const Material wall{120, 10.0f, 0.0f};
  std::vector<Solid> solids{
      {Ellipsoid{{5, 0, 1}, {1, 1, 1}}, leaves},
      {make_box({10, 0, 1}, {1, 4, 4}, 0.0f), wall},
      {Ellipsoid{{15, 0, 1}, {1, 1, 1}}, leaves},
  };
  const World world(std::nullopt, std::move(solids));
  std::array<Hit, 4> hits{};
  const Ray ray{{0, 0, 1}, {1, 0, 0}};
  ASSERT_EQ(world.cast_all(ray, 100.0f, hits), 2u);
  EXPECT_EQ(hits[0].primitive_id, 0u);
  EXPECT_FLOAT_EQ(hits[0].distance, 4.0f);
  EXPECT_EQ(hits[1].primitive_id, 1u);
  EXPECT_FLOAT_EQ(hits[1].distance, 9.5f);
  EXPECT_EQ(world.cast(ray, 100.0f)->primitive_id, 0u);
  EXPECT_EQ(world.cast_all(ray, 100.0f, std::span(hits).first(1)), 1u);
  EXPECT_EQ(hits[0].primitive_id, 0u);
}

TEST(World, GroundOnlyAndEmptyWorlds) {
  const World ground_only(Ground{HeightField{.base_height = 0.0f, .waves = {}}, Material{}}, {});
  const auto hit = ground_only.cast({{0, 0, 2}, {0, 0, -1}}, 100.0f);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->primitive_id, World::kGroundId);
  EXPECT_FLOAT_EQ(hit->distance, 2.0f);
  const World empty(std::nullopt, {});
  EXPECT_FALSE(empty.cast({{0, 0, 2}, {0, 0, -1}}, 100.0f));
  std::array<Hit, 2> hits{};
  EXPECT_EQ(empty.cast_all({{0, 0, 2}, {0, 0, -1}}, 100.0f, hits), 0u);
}

}  // namespace
}  // namespace lrodom::sim
