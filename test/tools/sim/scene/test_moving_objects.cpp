#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "tools/sim/scene/moving_objects.hpp"
#include "tools/sim/world/world.hpp"

namespace lrodom::sim {
namespace {

constexpr TimeNs kSec = core::kNsPerSec;

MovingObject walker_at_y(double y, std::uint8_t reflectivity) {
  MovingObjectConfig c;
  c.waypoints = {{0.0, y, 0.0}, {10.0, y, 0.0}};
  c.speed_mps = 1.0;
  c.material.lidar_reflectivity = reflectivity;
  return MovingObject(c);
}

MovingObject car_at_x(double x, double speed) {
  MovingObjectConfig c;
  c.kind = ObjectKind::kCar;
  c.size = kCarSize;
  c.waypoints = {{x, -50.0, 0.0}, {x, 50.0, 0.0}};  // driving along +y
  c.speed_mps = speed;
  c.start_offset_m = 50.0;  // at y = 0 at time 0
  return MovingObject(c);
}

TEST(MovingObjects, IdsStayClearOfTheStaticWorld) {
  EXPECT_FALSE(MovingObjects::is_moving_id(0));
  EXPECT_FALSE(MovingObjects::is_moving_id(1'000'000));
  EXPECT_FALSE(MovingObjects::is_moving_id(World::kGroundId));
  EXPECT_TRUE(MovingObjects::is_moving_id(MovingObjects::id_of(0)));
  EXPECT_TRUE(MovingObjects::is_moving_id(MovingObjects::id_of(MovingObjects::kMaxObjects - 1)));
  EXPECT_FALSE(MovingObjects::is_moving_id(MovingObjects::kFirstId + MovingObjects::kMaxObjects));
}

TEST(MovingObjects, CastReturnsTheNearestObjectWithItsVelocity) {
  std::vector<MovingObject> list;
  list.push_back(car_at_x(20.0, 6.0));  // id_of(0), far
  list.push_back(car_at_x(10.0, 4.0));  // id_of(1), near
  const MovingObjects objects(std::move(list));
  const Ray ray{{0.0f, 0.0f, 0.75f}, {1.0f, 0.0f, 0.0f}};
  // At time 0 both cars sit across the ray; the near one's side is at x = 10 - 0.9.
  const auto hit = objects.cast(ray, 100.0f, 0);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->hit.primitive_id, MovingObjects::id_of(1));
  EXPECT_NEAR(hit->hit.distance, 9.1f, 1e-4f);
  EXPECT_NEAR(hit->velocity.x(), 0.0f, 1e-5f);
  EXPECT_NEAR(hit->velocity.y(), 4.0f, 1e-5f);
  // One second later the near car has moved 4 m along y, out of the ray (half length 2.25 m),
  // while the far one has moved 6 m: neither is hit.
  EXPECT_FALSE(objects.cast(ray, 100.0f, 1 * kSec));
  // Half a second later the near car is 2 m on (still across), the far one 3 m on (gone).
  const auto half = objects.cast(ray, 100.0f, kSec / 2);
  ASSERT_TRUE(half);
  EXPECT_EQ(half->hit.primitive_id, MovingObjects::id_of(1));
  // Range limits what is found.
  EXPECT_FALSE(objects.cast(ray, 9.0f, 0));
}

TEST(MovingObjects, BoxAtAndObjectAtLabelPoints) {
  std::vector<MovingObject> list;
  list.push_back(walker_at_y(0.0, 40));
  list.push_back(walker_at_y(5.0, 60));
  const MovingObjects objects(std::move(list));
  const auto box = objects.box_at(MovingObjects::id_of(1), 3 * kSec);
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->box.center.x(), 3.0f, 1e-5f);
  EXPECT_NEAR(box->box.center.y(), 5.0f, 1e-5f);
  EXPECT_FALSE(objects.box_at(0, 0));
  EXPECT_FALSE(objects.box_at(MovingObjects::id_of(2), 0));

  EXPECT_EQ(objects.object_at({3.1f, 5.1f, 1.0f}, 3 * kSec), MovingObjects::id_of(1));
  EXPECT_EQ(objects.object_at({3.1f, 0.0f, 1.0f}, 3 * kSec), MovingObjects::id_of(0));
  EXPECT_FALSE(objects.object_at({3.1f, 2.5f, 1.0f}, 3 * kSec));
  EXPECT_FALSE(objects.object_at({3.1f, 5.1f, 1.0f}, 6 * kSec));  // it has walked on
}

}  // namespace
}  // namespace lrodom::sim
