// lrodomd's side of systemd's notify protocol against a fake manager socket: nothing without
// NOTIFY_SOCKET; READY with its status; a status sent once per change; the watchdog petted at half
// its timeout only while healthy; health lost for an overrun or a stalled thread, the latter
// through the real heartbeat monitor watching a real thread that stops beating.

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "daemon/app/systemd_notifier.hpp"
#include "daemon/runtime/heartbeat_monitor.hpp"
#include "test/daemon/app/fake_notify_socket.hpp"

namespace lrodom::daemon {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
using lrodom::test::FakeNotifySocket;

std::string socket_path() {
  return ::testing::TempDir() + "lrodom-notify-" + std::to_string(::getpid());
}

TEST(SystemdNotifier, SaysNothingWithoutNotifySocket) {
  ::unsetenv("NOTIFY_SOCKET");
  ::setenv("WATCHDOG_USEC", "400000", 1);
  SystemdNotifier n;
  EXPECT_FALSE(n.active());
  EXPECT_FALSE(n.watchdog_timeout().has_value());
  n.ready("x");  // must not crash or block
  ::unsetenv("WATCHDOG_USEC");
}

TEST(SystemdNotifier, ReadyThenEachStatusChangeOnceThenStopping) {
  FakeNotifySocket manager(socket_path());
  ::unsetenv("WATCHDOG_USEC");
  SystemdNotifier n;
  ASSERT_TRUE(n.active());
  EXPECT_FALSE(n.watchdog_timeout().has_value());
  n.ready("odometry: initialising");
  EXPECT_EQ(manager.next(1s), "READY=1\nSTATUS=odometry: initialising");
  n.status("odometry: initialising");  // unchanged: not sent
  n.status("odometry: lidar");
  EXPECT_EQ(manager.next(1s), "STATUS=odometry: lidar");
  n.watchdog(true, Clock::now());  // no watchdog configured: nothing
  n.stopping("stopping on SIGTERM");
  EXPECT_EQ(manager.next(1s), "STOPPING=1\nSTATUS=stopping on SIGTERM");
  EXPECT_FALSE(manager.next(50ms).has_value());
}

TEST(SystemdNotifier, PetsAtHalfTheTimeoutOnlyWhileHealthy) {
  FakeNotifySocket manager(socket_path());
  ::setenv("WATCHDOG_USEC", "400000", 1);
  SystemdNotifier n;
  ::unsetenv("WATCHDOG_USEC");
  ASSERT_EQ(n.watchdog_timeout(), std::chrono::microseconds(400'000));
  const Clock::time_point t0 = Clock::now();
  n.watchdog(true, t0);
  EXPECT_EQ(manager.next(1s), "WATCHDOG=1");
  n.watchdog(true, t0 + 150ms);  // before half the timeout: not yet
  EXPECT_FALSE(manager.next(50ms).has_value());
  n.watchdog(true, t0 + 200ms);
  EXPECT_EQ(manager.next(1s), "WATCHDOG=1");
  n.watchdog(false, t0 + 500ms);  // unhealthy: never petted, however long it has been
  n.watchdog(false, t0 + 900ms);
  EXPECT_FALSE(manager.next(50ms).has_value());
  n.watchdog(true, t0 + 950ms);
  EXPECT_EQ(manager.next(1s), "WATCHDOG=1");
}

TEST(SystemdNotifier, AnOverrunCostsHealthUntilTheNextCheck) {
  SystemdNotifier n;
  EXPECT_TRUE(n.healthy(true, 0));
  EXPECT_FALSE(n.healthy(true, 1));  // a scan went over the budget since the last check
  EXPECT_TRUE(n.healthy(true, 1));
  EXPECT_FALSE(n.healthy(false, 1));  // a stalled thread
}

TEST(SystemdNotifier, AStalledCoreThreadStopsTheWatchdog) {
  FakeNotifySocket manager(socket_path());
  ::setenv("WATCHDOG_USEC", "200000", 1);
  SystemdNotifier n;
  ::unsetenv("WATCHDOG_USEC");
  std::atomic<bool> stall{false};
  drivers::io::WorkerThread core("lrodom-core");
  core.start([&] {
    while (!core.stop_requested()) {
      if (!stall.load()) core.beat();  // stalled: still running, no longer making progress
      std::this_thread::sleep_for(1ms);
    }
  });
  HeartbeatMonitor heartbeats(100ms);
  const Clock::time_point t0 = Clock::now();
  heartbeats.watch(core, t0);
  // The supervisor's loop, on the test's clock: check the heartbeats, pet if healthy.
  const auto supervise = [&](Clock::time_point at) {
    heartbeats.check(at);
    n.watchdog(n.healthy(heartbeats.all_alive(), 0), at);
  };
  std::this_thread::sleep_for(5ms);
  supervise(t0 + 50ms);
  EXPECT_EQ(manager.next(1s), "WATCHDOG=1");
  std::this_thread::sleep_for(5ms);  // beats after that check, so the next one sees it move
  stall = true;
  std::this_thread::sleep_for(20ms);  // past the last beat
  const std::uint64_t frozen = core.heartbeat();
  std::this_thread::sleep_for(5ms);
  ASSERT_EQ(core.heartbeat(), frozen);
  supervise(t0 + 200ms);  // still for under 100 ms since first seen frozen: alive, petted
  EXPECT_EQ(manager.next(1s), "WATCHDOG=1");
  supervise(t0 + 400ms);  // still for 200 ms: stalled
  EXPECT_FALSE(heartbeats.all_alive());
  supervise(t0 + 600ms);
  EXPECT_FALSE(manager.next(100ms).has_value());
  core.stop();
}

}  // namespace
}  // namespace lrodom::daemon
