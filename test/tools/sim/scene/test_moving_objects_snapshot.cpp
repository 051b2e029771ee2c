#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tools/sim/scene/moving_objects_snapshot.hpp"

namespace lrodom::sim {
namespace {

// A car turning on a circle of 8 m radius at 6 m/s (centripetal 4.5 m/s^2) and a pedestrian
// walking back and forth: the hardest first-order case the scenarios hold.
MovingObjects scene() {
  MovingObjectConfig car;
  car.kind = ObjectKind::kCar;
  car.size = kCarSize;
  car.mode = PathMode::kLoop;
  car.speed_mps = 6.0;
  for (int i = 0; i <= 16; ++i) {
    const double a = 2.0 * M_PI * (i % 16) / 16.0;
    car.waypoints.emplace_back(20.0 + 8.0 * std::cos(a), 8.0 * std::sin(a), 0.0);
  }
  MovingObjectConfig walker;
  walker.waypoints = {{12.0, -4.0, 0.0}, {12.0, 4.0, 0.0}};
  walker.speed_mps = 1.5;
  std::vector<MovingObject> objects;
  objects.emplace_back(car);
  objects.emplace_back(walker);
  return MovingObjects(std::move(objects));
}

TEST(MovingObjectsSnapshot, AgreesWithTheExactCastOverALidarPacket) {
  const MovingObjects objects = scene();
  MovingObjectsSnapshot snapshot;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> azimuth(-0.9f, 0.9f), elevation(-0.25f, 0.25f);
  int hits = 0;
  for (int packet = 0; packet < 200; ++packet) {
    const TimeNs t0 = packet * 37'000'000LL;  // spread over 7.4 s of motion
    snapshot.update(objects, t0);
    for (int r = 0; r < 200; ++r) {
      const TimeNs t = t0 + (r * 1'327'104LL) / 200;  // firings inside the packet
      const float az = azimuth(rng), el = elevation(rng);
      const Ray ray{
          {0.0f, 0.0f, 1.0f},
          Eigen::Vector3f(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el))};
      const auto exact = objects.cast(ray, 100.0f, t);
      const auto fast = snapshot.cast(ray, 100.0f, t);
      ASSERT_EQ(exact.has_value(), fast.has_value()) << packet << " " << r;
      if (!exact) continue;
      ++hits;
      EXPECT_EQ(fast->hit.primitive_id, exact->hit.primitive_id);
      // Micrometres of second-order motion; grazing hits on a box edge magnify them a little.
      EXPECT_NEAR(fast->hit.distance, exact->hit.distance, 1e-4f);
      EXPECT_LT((fast->velocity - exact->velocity).norm(), 1e-2f);
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(MovingObjectsSnapshot, RaysFarFromTheUpdateAreCastExactly) {
  // 2 s after the update the car has gone 12 m round its circle: the first-order boxes would be
  // far off, so the snapshot must cast the objects where they are then.
  const MovingObjects objects = scene();
  MovingObjectsSnapshot snapshot;
  snapshot.update(objects, 0);
  const TimeNs later = 2 * core::kNsPerSec;
  int hits = 0;
  for (int i = 0; i < 360; ++i) {
    const float az = static_cast<float>(i) * 0.25f * static_cast<float>(M_PI) / 180.0f - 0.8f;
    const Ray ray{{0.0f, 0.0f, 1.0f}, Eigen::Vector3f(std::cos(az), std::sin(az), 0.0f)};
    const auto exact = objects.cast(ray, 100.0f, later);
    const auto fast = snapshot.cast(ray, 100.0f, later);
    ASSERT_EQ(exact.has_value(), fast.has_value()) << i;
    if (!exact) continue;
    ++hits;
    EXPECT_EQ(fast->hit.distance, exact->hit.distance);
  }
  EXPECT_GT(hits, 10);
}

TEST(MovingObjectsSnapshot, EmptySceneHitsNothing) {
  MovingObjectsSnapshot snapshot;
  snapshot.update(MovingObjects(), 0);
  EXPECT_FALSE(snapshot.cast(Ray{{0, 0, 0}, {1, 0, 0}}, 100.0f, 0).has_value());
}

}  // namespace
}  // namespace lrodom::sim
