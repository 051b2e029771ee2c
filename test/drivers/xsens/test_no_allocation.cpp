// The assembler and its clock mapper allocate nothing once constructed: this binary replaces
// the global operator new to count calls around a steady stream of frames.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

#include "drivers/xsens/imu_sample_assembler.hpp"
#include "test/drivers/xsens/mti_test_stream.hpp"

namespace {
// Relaxed: only the test's own thread allocates while it reads the count.
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// Not inlined: g++ would otherwise see free() meet a new-expression's pointer and warn
// (-Wmismatched-new-delete), although this operator new is malloc.
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

namespace xs = lrodom::drivers::xsens;

TEST(AssemblerAllocation, NoneAfterConstruction) {
  lrodom::test::SyntheticMtiClock clock;
  const auto frames = lrodom::test::mti_stream(clock, 60 * 400);
  xs::ImuSampleAssembler assembler{xs::ImuSampleAssemblerConfig{}};
  std::uint64_t samples = 0;
  const std::uint64_t before = g_allocations.load(std::memory_order_relaxed);
  for (const auto& f : frames) {
    samples += assembler.add_frame(f).outcome == xs::FrameOutcome::kSampleComplete ? 1 : 0;
  }
  const std::uint64_t after = g_allocations.load(std::memory_order_relaxed);
  EXPECT_EQ(after - before, 0u);
  EXPECT_EQ(samples, 60u * 400u);
  EXPECT_GT(before, 0u);  // the counter does count: building the stream allocated
}

}  // namespace
