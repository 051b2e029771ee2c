// The input merger against orders worked out by hand, and against the sorted order of the
// inputs (the truth the watermark promises) under random and real thread schedules.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <deque>
#include <random>
#include <thread>
#include <tuple>
#include <vector>

#include "core/common/spsc_ring.hpp"
#include "core/common/stream_watermark.hpp"
#include "core/pipeline/input_merger.hpp"

namespace lrodom::core {
namespace {

using Item = std::pair<InputStream, TimeNs>;
constexpr auto kImu = InputStream::kImu;
constexpr auto kRadar = InputStream::kRadar;
constexpr auto kLidar = InputStream::kLidar;

// Streams held as queues in one thread, as a single-threaded replay holds them.
struct Queues {
  std::array<std::deque<TimeNs>, kInputStreams> items;
  std::array<TimeNs, kInputStreams> watermarks{kStreamFinished, kStreamFinished, kStreamFinished};

  std::array<StreamView, kInputStreams> views() const {
    std::array<StreamView, kInputStreams> v;
    for (std::size_t i = 0; i < kInputStreams; ++i) {
      if (!items[i].empty()) v[i].head = items[i].front();
      v[i].watermark = watermarks[i];
    }
    return v;
  }
  // Releases what the merger allows, in its order.
  std::vector<Item> drain(InputMerger& merger) {
    std::vector<Item> out;
    while (const auto s = merger.next(views())) {
      auto& q = items[static_cast<std::size_t>(*s)];
      out.emplace_back(*s, q.front());
      q.pop_front();
    }
    return out;
  }
};

TEST(InputMerger, ReleasesInTimeOrderWithTheImuFirstOnEqualTimes) {
  Queues q;
  q.items[0] = {0, 10, 20, 30, 40, 50, 60};  // IMU, 100 Hz
  q.items[1] = {3, 53};                      // radar measurement times
  q.items[2] = {50};                         // a scan ending at 50
  InputMerger merger;
  const std::vector<Item> expected{{kImu, 0},  {kRadar, 3}, {kImu, 10},   {kImu, 20},   {kImu, 30},
                                   {kImu, 40}, {kImu, 50},  {kLidar, 50}, {kRadar, 53}, {kImu, 60}};
  EXPECT_EQ(q.drain(merger), expected);
  EXPECT_TRUE(InputMerger::all_finished(q.views()));
  EXPECT_EQ(merger.stats().released, 10u);
  EXPECT_EQ(merger.stats().out_of_order, 0u);
}

TEST(InputMerger, HoldsAScanBackUntilTheImuAndTheRadarHaveReachedItsEnd) {
  Queues q;
  q.items[2] = {100};
  q.watermarks = {95, 120, 100};
  InputMerger merger;
  EXPECT_TRUE(q.drain(merger).empty()) << "the IMU may still deliver a sample at 96..100";
  q.watermarks[0] = 100;
  q.watermarks[1] = 99;
  EXPECT_TRUE(q.drain(merger).empty()) << "the radar may still deliver a cycle measured at 100";
  q.watermarks[1] = 100;
  EXPECT_EQ(q.drain(merger), (std::vector<Item>{{kLidar, 100}}));
  EXPECT_FALSE(InputMerger::all_finished(q.views()));
}

TEST(InputMerger, AStreamWithAHeadNeverHoldsTheOthersBack) {
  // A radar cycle waiting at 80 says nothing earlier will come from the radar.
  Queues q;
  q.items[0] = {40, 60};
  q.items[1] = {80};
  q.watermarks = {60, 0, 60};  // the radar's own watermark lags
  InputMerger merger;
  EXPECT_EQ(q.drain(merger), (std::vector<Item>{{kImu, 40}, {kImu, 60}}));
}

TEST(InputMerger, AScanGoesWithTheImuUpToItsEndAndBeforeTheSamplePastIt) {
  Queues q;
  q.items[0] = {95, 100};
  q.items[2] = {102};
  q.watermarks = {100, kStreamFinished, kStreamFinished};
  InputMerger merger;
  EXPECT_EQ(q.drain(merger), (std::vector<Item>{{kImu, 95}, {kImu, 100}}))
      << "the IMU may still deliver a sample at 101..102";
  q.items[0] = {105};
  q.watermarks[0] = 105;
  EXPECT_EQ(q.drain(merger), (std::vector<Item>{{kLidar, 102}, {kImu, 105}}));
}

TEST(InputMerger, WithALeadAScanWaitsOnlyForTheRadarCyclesMeasuredThatLongBeforeItsEnd) {
  // A 30 ms lead: the scan ending at 100 uses the cycles measured up to 70. The radar, complete
  // up to 70 only (a cycle measured at 97 is still on the bus), does not hold it back.
  Queues q;
  q.items[0] = {95, 100, 105, 110, 115, 120, 125, 130};
  q.items[1] = {65};
  q.items[2] = {100};
  q.watermarks = {130, 70, 100};
  InputMerger merger(30);
  // The cycle at 65 is placed at 95, after the IMU sample there; the IMU sample at 105 waits
  // for the radar to be complete up to 75.
  EXPECT_EQ(q.drain(merger),
            (std::vector<Item>{{kImu, 95}, {kRadar, 65}, {kImu, 100}, {kLidar, 100}}));
  // The cycle measured at 97 arrives (and the LiDAR is complete up to 130): placed at 127, it
  // comes after the scan and the IMU up to 125; the sample at 130 waits for the radar to be
  // complete up to 100.
  q.items[1] = {97};
  q.watermarks[1] = 97;
  q.watermarks[2] = 130;
  EXPECT_EQ(q.drain(merger),
            (std::vector<Item>{
                {kImu, 105}, {kImu, 110}, {kImu, 115}, {kImu, 120}, {kImu, 125}, {kRadar, 97}}));
  // A radar complete only up to 69 might still deliver a cycle the scan uses: it waits.
  Queues held;
  held.items[2] = {100};
  held.watermarks = {130, 69, 100};
  InputMerger waiting(30);
  EXPECT_TRUE(held.drain(waiting).empty());
  held.watermarks[1] = 70;
  EXPECT_EQ(held.drain(waiting), (std::vector<Item>{{kLidar, 100}}));
  // Without the lead the scan waits for the radar to reach its end.
  Queues no_lead;
  no_lead.items[2] = {100};
  no_lead.watermarks = {130, 99, 100};
  InputMerger at_once;
  EXPECT_TRUE(no_lead.drain(at_once).empty());
  no_lead.watermarks[1] = 100;
  EXPECT_EQ(no_lead.drain(at_once), (std::vector<Item>{{kLidar, 100}}));
  EXPECT_EQ(merger.stats().out_of_order, 0u);
}

TEST(InputMerger, CountsAProducerThatBrokeItsWatermark) {
  Queues q;
  q.items[0] = {10, 20};
  q.watermarks = {20, kStreamFinished, kStreamFinished};
  InputMerger merger;
  EXPECT_EQ(q.drain(merger).size(), 2u);
  q.items[1] = {15};  // a radar cycle claiming a time already passed
  EXPECT_EQ(q.drain(merger), (std::vector<Item>{{kRadar, 15}}));
  EXPECT_EQ(merger.stats().out_of_order, 1u);
}

TEST(StreamWatermark, RefusesAndCountsAnItemBehindItAndNeverMovesBack) {
  StreamWatermark w;
  EXPECT_TRUE(w.admit(-5));  // nothing published yet
  w.advance(100);
  EXPECT_EQ(w.watermark(), 100);
  EXPECT_TRUE(w.admit(100));
  EXPECT_FALSE(w.admit(99));
  EXPECT_EQ(w.late(), 1u);
  w.advance(50);
  EXPECT_EQ(w.watermark(), 100);
  w.finish();
  EXPECT_EQ(w.watermark(), kStreamFinished);
}

// Three streams of the rates lrodom sees (IMU 200 Hz, radar 20 Hz with a measurement time ahead
// of its arrival, LiDAR 10 Hz) with keys that sometimes coincide, and their sorted order: the
// truth every schedule must reproduce.
struct Inputs {
  std::array<std::vector<TimeNs>, kInputStreams> keys;
  // Each radar cycle arrives (its watermark moves) this long after its measurement time.
  static constexpr TimeNs kRadarLatency = 40;
  std::vector<Item> sorted() const {
    std::vector<Item> all;
    for (std::size_t i = 0; i < kInputStreams; ++i) {
      for (TimeNs k : keys[i]) all.emplace_back(static_cast<InputStream>(i), k);
    }
    std::sort(all.begin(), all.end(), [](const Item& a, const Item& b) {
      return std::tie(a.second, a.first) < std::tie(b.second, b.first);
    });
    return all;
  }
};

Inputs make_inputs() {
  Inputs in;
  for (TimeNs t = 0; t <= 2000; t += 5) in.keys[0].push_back(t);
  for (TimeNs t = 0; t <= 2000; t += 50) in.keys[1].push_back(t);  // equal to IMU keys
  for (TimeNs t = 100; t <= 2000; t += 100) in.keys[2].push_back(t);
  return in;
}

TEST(InputMerger, EveryScheduleGivesTheSortedOrder) {
  const Inputs in = make_inputs();
  const std::vector<Item> truth = in.sorted();
  std::mt19937 rng(7);
  for (int schedule = 0; schedule < 200; ++schedule) {
    Queues q;
    q.watermarks.fill(std::numeric_limits<TimeNs>::min());
    std::array<std::size_t, kInputStreams> pushed{};
    InputMerger merger;
    std::vector<Item> out;
    // Each step either one producer pushes its next item (then advances its watermark) or the
    // consumer drains what it may; which, at random.
    while (out.size() < truth.size()) {
      const std::size_t who = std::uniform_int_distribution<std::size_t>(0, kInputStreams)(rng);
      if (who < kInputStreams) {
        if (pushed[who] == in.keys[who].size()) {
          q.watermarks[who] = kStreamFinished;
          continue;
        }
        const TimeNs key = in.keys[who][pushed[who]++];
        q.items[who].push_back(key);
        q.watermarks[who] = key;
      } else {
        const std::vector<Item> part = q.drain(merger);
        out.insert(out.end(), part.begin(), part.end());
      }
    }
    ASSERT_EQ(out, truth) << "schedule " << schedule;
    EXPECT_EQ(merger.stats().out_of_order, 0u);
  }
}

// The daemon's shape: one producer thread per stream pushing into its own SPSC ring, the core
// thread popping what the merger releases. Run under ThreadSanitizer by tools/test.sh.
TEST(InputMerger, ThreadsAndRingsGiveTheSortedOrder) {
  const Inputs in = make_inputs();
  const std::vector<Item> truth = in.sorted();
  for (int run = 0; run < 20; ++run) {
    std::array<SpscRing<TimeNs>, kInputStreams> rings{SpscRing<TimeNs>(8), SpscRing<TimeNs>(8),
                                                      SpscRing<TimeNs>(8)};
    std::array<StreamWatermark, kInputStreams> watermarks;
    std::vector<std::thread> producers;
    for (std::size_t i = 0; i < kInputStreams; ++i) {
      producers.emplace_back([&, i] {
        for (TimeNs key : in.keys[i]) {
          ASSERT_TRUE(watermarks[i].admit(key));
          while (!rings[i].try_push(key)) std::this_thread::yield();  // back-pressure
          watermarks[i].advance(key);
        }
        watermarks[i].finish();
      });
    }
    InputMerger merger;
    std::vector<Item> out;
    for (;;) {
      std::array<StreamView, kInputStreams> views;
      for (std::size_t i = 0; i < kInputStreams; ++i) {
        views[i].watermark = watermarks[i].watermark();  // before the head (stream_watermark.hpp)
        if (const TimeNs* head = rings[i].try_front()) views[i].head = *head;
      }
      if (InputMerger::all_finished(views)) break;
      const auto s = merger.next(views);
      if (!s) {
        std::this_thread::yield();
        continue;
      }
      auto& ring = rings[static_cast<std::size_t>(*s)];
      out.emplace_back(*s, *ring.try_front());
      ring.release();
    }
    for (std::thread& t : producers) t.join();
    ASSERT_EQ(out, truth) << "run " << run;
  }
}

}  // namespace
}  // namespace lrodom::core
