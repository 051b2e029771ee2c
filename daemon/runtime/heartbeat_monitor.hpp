#pragma once
// The supervisor's view of the threads' heartbeats (worker_thread.hpp). A thread whose loop
// still runs but whose heartbeat has not advanced for `stall_after` is stalled: stuck in a call
// that does not return (a blocking system call, a lock held elsewhere, a computation that does
// not end) or starved of CPU by higher priorities. Waiting is not stalling: every wait of the
// loops (for room in a ring, for data) beats. A thread is well again as soon as its heartbeat
// moves. A loop that has ended (a replay's end, a stop) is not stalled.
// The supervisor reports the changes; systemd's watchdog is petted only while none is stalled.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "daemon/runtime/still_counter.hpp"
#include "drivers/io/worker_thread.hpp"

namespace lrodom::daemon {

struct HeartbeatChange {
  std::string thread;
  bool stalled = false;  // it has just stalled; false: it is no longer stalled
  bool ended = false;    // no longer stalled because its loop has ended, not because it moved
  std::chrono::nanoseconds still_for{0};  // how long its heartbeat had not moved
};

class HeartbeatMonitor {
 public:
  explicit HeartbeatMonitor(std::chrono::nanoseconds stall_after) : stall_after_(stall_after) {}

  // The threads to watch; each must outlive the monitor.
  void watch(const drivers::io::WorkerThread& thread, std::chrono::steady_clock::time_point now);

  // Reads every heartbeat at `now`: the threads that have stalled or recovered since the last
  // check, in the order they were watched.
  std::vector<HeartbeatChange> check(std::chrono::steady_clock::time_point now);

  // No watched thread stalled at the last check.
  bool all_alive() const noexcept;

 private:
  struct Watched {
    const drivers::io::WorkerThread* thread;
    StillCounter heartbeat;
  };
  std::chrono::nanoseconds stall_after_;
  std::vector<Watched> watched_;
};

}  // namespace lrodom::daemon
