// estimate() must not touch the heap: the global allocation functions are replaced in this
// binary (alone, so other tests keep the standard ones) and count calls while armed.

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>

#include "core/radar/ego_velocity.hpp"
#include "test/core/radar/radar_scene.hpp"

namespace {

// Relaxed: the counter is read on the thread that armed it, after the calls it counts.
std::atomic<bool> g_armed{false};
std::atomic<std::size_t> g_allocations{0};

void* counted_allocation(std::size_t size) {
  if (g_armed.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void* counted_aligned_allocation(std::size_t size, std::align_val_t alignment) {
  if (g_armed.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
  const std::size_t a = static_cast<std::size_t>(alignment);
  const std::size_t rounded = (size + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded == 0 ? a : rounded)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) { return counted_allocation(size); }
void* operator new[](std::size_t size) { return counted_allocation(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocation(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocation(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t a) {
  return counted_aligned_allocation(size, a);
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return counted_aligned_allocation(size, a);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace lrodom::core {
namespace {

using test::add_static_grid;
using test::kDeg;
using test::make_target;
using test::push;

TEST(EgoVelocityAllocation, CounterSeesAllocations) {
  g_allocations = 0;
  g_armed = true;
  auto* p = new int(3);
  g_armed = false;
  delete p;
  EXPECT_EQ(g_allocations.load(), 1u);
}

TEST(EgoVelocityAllocation, EstimateAllocatesNothing) {
  const Eigen::Vector3d velocity(1.2, -0.3, 0.05);
  // Scans of every outcome: valid with movers, zero velocity, ill-conditioned, too few.
  auto scans = std::make_unique<RadarScan[]>(4);
  add_static_grid(scans[0], velocity);
  for (int k = 0; k < 12; ++k) {
    push(scans[0], make_target(10.0 + k, (-40.0 + 7.0 * k) * kDeg, 0.0, velocity,
                               Eigen::Vector3d(2.0 + 0.3 * k, 1.0, 0.0), 25.0, 0.0));
  }
  add_static_grid(scans[1], Eigen::Vector3d::Zero());
  for (int k = 0; k < 10; ++k) push(scans[2], make_target(10.0 + k, 0.0, 0.0, velocity));
  push(scans[3], make_target(10.0, 0.0, 0.0, velocity));
  for (int i = 0; i < scans[0].count; ++i) {
    scans[0].points[i].radial_speed_mps += static_cast<float>(0.03 * std::sin(1.3 * i));
  }

  auto estimator = std::make_unique<EgoVelocityEstimator>(EgoVelocityConfig{});
  auto split = std::make_unique<RadarSplit>();
  for (int warm = 0; warm < 10; ++warm) estimator->estimate(scans[warm % 4], *split);

  g_allocations = 0;
  g_armed = true;
  int valid = 0;
  for (int k = 0; k < 1000; ++k) valid += estimator->estimate(scans[k % 4], *split).valid();
  g_armed = false;
  EXPECT_EQ(g_allocations.load(), 0u);
  EXPECT_EQ(valid, 500);  // the valid and the zero-velocity scans
}

}  // namespace
}  // namespace lrodom::core
