#include <gtest/gtest.h>

#include "tools/sim/radar/multipath.hpp"

namespace lrodom::sim {
namespace {

World one_wall() {
  // A wall 0.4 m thick whose face towards -y lies in the plane y = 5, 20 m long and 6 m high.
  std::vector<Solid> solids;
  solids.push_back({make_box({0, 5.2f, 3}, {20, 0.4f, 6}, 0.0f), Material{}});
  // A small box makes no mirror.
  solids.push_back({make_box({10, -5, 0.5f}, {1, 1, 1}, 0.0f), Material{}});
  return World(std::nullopt, std::move(solids));
}

TEST(Multipath, FindsOnlyLargeVerticalFaces) {
  const World world = one_wall();
  const auto walls = find_mirror_walls(world, 20.0);
  // The two 20 m x 6 m faces qualify; the 0.4 m x 6 m ends and the small box do not.
  ASSERT_EQ(walls.size(), 2u);
  bool found_front = false;
  for (const auto& w : walls) {
    if (w.normal.isApprox(Eigen::Vector3d(0, -1, 0), 1e-6)) {
      found_front = true;
      EXPECT_NEAR(w.center.y(), 5.0, 1e-6);
      EXPECT_NEAR(w.half_width, 10.0, 1e-6);
      EXPECT_NEAR(w.half_height, 3.0, 1e-6);
    }
  }
  EXPECT_TRUE(found_front);
}

TEST(Multipath, MirrorsAcrossTheFace) {
  const auto walls = find_mirror_walls(one_wall(), 20.0);
  const MirrorWall* front = nullptr;
  for (const auto& w : walls) {
    if (w.normal.y() < -0.5) front = &w;
  }
  ASSERT_NE(front, nullptr);
  // Radar at the origin, target 8 m ahead and 2 m left: 3 m before the wall, image 3 m behind.
  const auto image = mirror_through(*front, {0, 0, 1}, {8, 2, 1}, {0, 1, 0});
  ASSERT_TRUE(image.has_value());
  EXPECT_TRUE(image->position.isApprox(Eigen::Vector3d(8, 8, 1), 1e-6));
  // Moving towards the wall, the image moves towards it from behind.
  EXPECT_TRUE(image->velocity.isApprox(Eigen::Vector3d(0, -1, 0), 1e-6));
  // A target whose specular point lies beyond the wall's end makes no image.
  EXPECT_FALSE(mirror_through(*front, {0, 0, 1}, {40, 2, 1}, {0, 0, 0}).has_value());
  // Nor one behind the wall.
  EXPECT_FALSE(mirror_through(*front, {0, 0, 1}, {8, 7, 1}, {0, 0, 0}).has_value());
}

}  // namespace
}  // namespace lrodom::sim
