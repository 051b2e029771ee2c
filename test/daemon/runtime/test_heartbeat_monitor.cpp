// HeartbeatMonitor against real threads whose loops beat, or do not, exactly when the test
// says; the times of the checks are the test's own, so the outcome does not depend on timing.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "daemon/runtime/heartbeat_monitor.hpp"

namespace lrodom::daemon {
namespace {

using std::chrono::milliseconds;
using Clock = std::chrono::steady_clock;

// A loop that beats once each time the test asks it to, and otherwise only waits.
class ObedientLoop {
 public:
  explicit ObedientLoop(const char* name) : worker_(name) {
    worker_.start([this] {
      while (!worker_.stop_requested()) {
        if (asked_.load() > done_.load()) {
          worker_.beat();
          done_.fetch_add(1);
        }
        std::this_thread::sleep_for(std::chrono::microseconds(100));
      }
    });
  }
  void beat_once() {
    const int target = asked_.fetch_add(1) + 1;
    while (done_.load() < target) std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  drivers::io::WorkerThread& worker() { return worker_; }

 private:
  std::atomic<int> asked_{0};
  std::atomic<int> done_{0};
  drivers::io::WorkerThread worker_;
};

TEST(HeartbeatMonitor, StillHeartbeatStallsAtTheLimitAndRecoversWhenItMoves) {
  ObedientLoop core("lrodom-core");
  ObedientLoop lidar("lrodom-lidar");
  HeartbeatMonitor monitor(milliseconds(1000));
  const Clock::time_point t0 = Clock::now();
  monitor.watch(core.worker(), t0);
  monitor.watch(lidar.worker(), t0);

  lidar.beat_once();
  EXPECT_TRUE(monitor.check(t0 + milliseconds(500)).empty());  // the LiDAR moved at 0.5 s
  EXPECT_TRUE(monitor.check(t0 + milliseconds(999)).empty());  // the core: still, not yet 1 s
  EXPECT_TRUE(monitor.all_alive());

  // The core still for 1 s: stalled; the LiDAR still only since 0.5 s.
  auto changes = monitor.check(t0 + milliseconds(1000));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].thread, "lrodom-core");
  EXPECT_TRUE(changes[0].stalled);
  EXPECT_EQ(changes[0].still_for, milliseconds(1000));
  EXPECT_FALSE(monitor.all_alive());
  EXPECT_TRUE(monitor.check(t0 + milliseconds(1100)).empty());  // reported once

  core.beat_once();
  changes = monitor.check(t0 + milliseconds(1200));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].thread, "lrodom-core");
  EXPECT_FALSE(changes[0].stalled);
  EXPECT_FALSE(changes[0].ended);
  EXPECT_EQ(changes[0].still_for, milliseconds(1200));
  EXPECT_TRUE(monitor.all_alive());

  // Now the LiDAR: still since 0.5 s.
  changes = monitor.check(t0 + milliseconds(1500));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].thread, "lrodom-lidar");
  EXPECT_TRUE(changes[0].stalled);
}

TEST(HeartbeatMonitor, LoopThatHasEndedIsNotStalled) {
  drivers::io::WorkerThread replay("lrodom-lidar");
  HeartbeatMonitor monitor(milliseconds(1000));
  const Clock::time_point t0 = Clock::now();
  replay.start([&] { replay.beat(); });  // a replay's loop that reached the capture's end
  replay.join();
  monitor.watch(replay, t0);
  EXPECT_TRUE(monitor.check(t0 + milliseconds(5000)).empty());
  EXPECT_TRUE(monitor.all_alive());
}

TEST(HeartbeatMonitor, StalledLoopThatEndsIsNoLongerStalled) {
  ObedientLoop core("lrodom-core");
  HeartbeatMonitor monitor(milliseconds(1000));
  const Clock::time_point t0 = Clock::now();
  monitor.watch(core.worker(), t0);
  ASSERT_EQ(monitor.check(t0 + milliseconds(2000)).size(), 1u);
  core.worker().stop();
  const auto changes = monitor.check(t0 + milliseconds(2200));
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_FALSE(changes[0].stalled);
  EXPECT_TRUE(changes[0].ended);  // not "progressing again"
  EXPECT_TRUE(monitor.all_alive());
}

}  // namespace
}  // namespace lrodom::daemon
