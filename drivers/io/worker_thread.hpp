#pragma once
// One of the daemon's threads, as every one of them needs it: a name that shows in top, ps -L
// and gdb, a stop flag its loop polls, and a heartbeat its loop advances, so that a supervisor
// can tell a thread that has stopped making progress from one that is only waiting. The loop
// itself, its counters (published_stats.hpp) and its scheduling (the daemon's thread set-up)
// are the owner's.

#include <pthread.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>

namespace lrodom::drivers::io {

class WorkerThread {
 public:
  // Linux keeps 15 characters of a thread's name; a longer one is cut there.
  explicit WorkerThread(std::string name);
  ~WorkerThread();  // stop()
  WorkerThread(const WorkerThread&) = delete;
  WorkerThread& operator=(const WorkerThread&) = delete;

  // Runs `loop` on a new thread, named; nothing if it runs already. The loop ends when it sees
  // stop_requested(), or of its own accord (a replay's end).
  void start(std::function<void()> loop);
  // Asks the loop to end and waits for it. Idempotent.
  void stop();
  // Waits for the loop to end of its own accord.
  void join();

  // For the loop: poll this in every wait, as often as the heartbeat.
  bool stop_requested() const noexcept { return stop_requested_.load(std::memory_order_relaxed); }
  // For the loop: once per iteration and in every wait, however long the loop waits there.
  void beat() noexcept { heartbeat_.fetch_add(1, std::memory_order_relaxed); }

  // Safe from any thread.
  const std::string& name() const noexcept { return name_; }
  std::uint64_t heartbeat() const noexcept { return heartbeat_.load(std::memory_order_relaxed); }
  // The loop has returned (a thread not started yet has not).
  bool ended() const noexcept { return ended_.load(std::memory_order_acquire); }

  // For the daemon to set the thread's scheduling and CPU set once it runs.
  pthread_t native_handle() { return thread_.native_handle(); }

 private:
  std::string name_;
  // Relaxed: flags and a counter with no data attached.
  std::atomic<bool> stop_requested_{false};
  std::atomic<std::uint64_t> heartbeat_{0};
  std::atomic<bool> ended_{false};
  std::thread thread_;
};

}  // namespace lrodom::drivers::io
