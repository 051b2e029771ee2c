#include "core/common/spsc_ring.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <thread>

namespace lrodom::core {
namespace {

TEST(SpscRing, RejectsCapacityThatIsNotAPowerOfTwo) {
  EXPECT_THROW(SpscRing<int>(0), std::invalid_argument);
  EXPECT_THROW(SpscRing<int>(3), std::invalid_argument);
  EXPECT_THROW(SpscRing<int>(1000), std::invalid_argument);
  EXPECT_NO_THROW(SpscRing<int>(1));
  EXPECT_NO_THROW(SpscRing<int>(1024));
}

TEST(SpscRing, EmptyRingPopsNothing) {
  SpscRing<int> ring(4);
  int out = -1;
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(out, -1);
  EXPECT_EQ(ring.try_front(), nullptr);
  EXPECT_EQ(ring.size_approx(), 0u);
}

TEST(SpscRing, FullRingRefusesAndEveryCapacitySlotIsUsable) {
  SpscRing<int> ring(4);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.try_push(i));
  EXPECT_EQ(ring.size_approx(), 4u);
  EXPECT_FALSE(ring.try_push(99));
  EXPECT_EQ(ring.try_claim(), nullptr);
  int out = -1;
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 0);
  EXPECT_TRUE(ring.try_push(4));  // one slot freed
  EXPECT_FALSE(ring.try_push(5));
  for (int expect = 1; expect <= 4; ++expect) {
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out, expect);
  }
  EXPECT_FALSE(ring.try_pop(out));
}

TEST(SpscRing, CapacityOneAlternates) {
  SpscRing<int> ring(1);
  int out = 0;
  for (int i = 0; i < 10; ++i) {
    EXPECT_TRUE(ring.try_push(i));
    EXPECT_FALSE(ring.try_push(i));
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out, i);
    EXPECT_FALSE(ring.try_pop(out));
  }
}

TEST(SpscRing, InPlaceClaimCommitAndFrontRelease) {
  // Slots that own storage are filled in place: the same slot objects come back round.
  SpscRing<std::array<int, 256>> ring(2);
  auto* a = ring.try_claim();
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(ring.try_claim(), a);  // not yet committed: same slot
  (*a)[0] = 7;
  (*a)[255] = 8;
  EXPECT_EQ(ring.try_front(), nullptr);  // invisible until commit
  ring.commit();
  auto* front = ring.try_front();
  ASSERT_EQ(front, a);
  EXPECT_EQ((*front)[0], 7);
  EXPECT_EQ((*front)[255], 8);
  ring.release();
  EXPECT_EQ(ring.try_front(), nullptr);
  auto* b = ring.try_claim();
  ring.commit();
  auto* c = ring.try_claim();
  ring.commit();
  EXPECT_NE(b, a);
  EXPECT_EQ(c, a);  // wrapped onto the first slot
}

TEST(SpscRing, SlotsAreBuiltByTheFactoryOnce) {
  int built = 0;
  struct Slot {
    int id;
  };
  SpscRing<Slot> ring(8, [&](std::size_t i) {
    ++built;
    return Slot{static_cast<int>(i) * 10};
  });
  EXPECT_EQ(built, 8);
  auto* s = ring.try_claim();
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->id, 0);
  ring.commit();
  s = ring.try_claim();
  EXPECT_EQ(s->id, 10);
}

TEST(SpscRing, IndicesLiveOnSeparateCacheLines) {
  // A ring whose index words shared a line would bounce it between the two cores.
  EXPECT_GE(sizeof(SpscRing<int>), 3u * 64u);
  EXPECT_EQ(alignof(SpscRing<int>), 64u);
}

struct Item {
  std::uint64_t sequence;
  std::uint64_t check;  // a function of sequence: a torn or stale slot would not match
};

TEST(SpscRing, TwoThreadsTenMillionItemsKeepOrderAndContent) {
  constexpr std::uint64_t kItems = 10'000'000;
  SpscRing<Item> ring(1024);
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kItems; ++i) {
      const Item item{i, i * 0x9E3779B97F4A7C15ull};
      while (!ring.try_push(item)) std::this_thread::yield();
    }
  });
  std::uint64_t expected = 0;
  std::uint64_t mismatches = 0;
  Item out{};
  while (expected < kItems) {
    if (!ring.try_pop(out)) {
      std::this_thread::yield();
      continue;
    }
    if (out.sequence != expected || out.check != expected * 0x9E3779B97F4A7C15ull) ++mismatches;
    ++expected;
  }
  producer.join();
  EXPECT_EQ(mismatches, 0u);
  EXPECT_FALSE(ring.try_pop(out));
}

TEST(SpscRing, TwoThreadsInPlaceLargeSlots) {
  constexpr std::uint64_t kItems = 200'000;
  SpscRing<std::array<std::uint64_t, 64>> ring(16);
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kItems; ++i) {
      std::array<std::uint64_t, 64>* slot = nullptr;
      while ((slot = ring.try_claim()) == nullptr) std::this_thread::yield();
      for (std::size_t k = 0; k < slot->size(); ++k) (*slot)[k] = i + k;
      ring.commit();
    }
  });
  std::uint64_t bad = 0;
  for (std::uint64_t i = 0; i < kItems; ++i) {
    const std::array<std::uint64_t, 64>* slot = nullptr;
    while ((slot = ring.try_front()) == nullptr) std::this_thread::yield();
    for (std::size_t k = 0; k < slot->size(); ++k) bad += (*slot)[k] != i + k;
    ring.release();
  }
  producer.join();
  EXPECT_EQ(bad, 0u);
}

}  // namespace
}  // namespace lrodom::core
