// WorkerThread: the name the kernel shows, the stop flag the loop sees, the heartbeat it
// advances, and whether its loop has ended.
#include <gtest/gtest.h>
#include <pthread.h>

#include <array>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "drivers/io/worker_thread.hpp"
#include "test/support/wait_for.hpp"

namespace lrodom::drivers::io {
namespace {

TEST(WorkerThread, KernelSeesTheNameCutToFifteenCharacters) {
  WorkerThread worker("lrodom-a-very-long-name");
  EXPECT_EQ(worker.name(), "lrodom-a-very-l");
  worker.start([&] {
    while (!worker.stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  // start() names the thread before it returns.
  std::array<char, 16> name{};
  ASSERT_EQ(pthread_getname_np(worker.native_handle(), name.data(), name.size()), 0);
  EXPECT_EQ(std::string(name.data()), "lrodom-a-very-l");
  worker.stop();
  EXPECT_TRUE(worker.ended());
}

TEST(WorkerThread, HeartbeatCountsTheLoopsBeatsAndStopEndsTheLoop) {
  WorkerThread worker("lrodom-test");
  std::atomic<int> beats{0};
  worker.start([&] {
    while (!worker.stop_requested()) {
      if (beats.load() < 25) {
        worker.beat();
        beats.fetch_add(1);
      }
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  });
  ASSERT_TRUE(test::wait_for([&] { return beats.load() == 25; }));
  EXPECT_EQ(worker.heartbeat(), 25u);
  EXPECT_FALSE(worker.ended());
  worker.stop();
  EXPECT_TRUE(worker.ended());
  worker.stop();  // idempotent
}

TEST(WorkerThread, LoopEndingByItselfIsEndedAndJoinWaitsForIt) {
  WorkerThread worker("lrodom-test");
  EXPECT_FALSE(worker.ended());  // not started
  worker.start([&] { worker.beat(); });
  worker.join();
  EXPECT_TRUE(worker.ended());
  EXPECT_EQ(worker.heartbeat(), 1u);
  EXPECT_FALSE(worker.stop_requested());
}

}  // namespace
}  // namespace lrodom::drivers::io
