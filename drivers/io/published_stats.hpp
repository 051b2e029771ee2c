#pragma once
// A driver thread's counters as others see them: the thread keeps its own copy and publishes it
// now and then; any thread reads the latest publication. While running the driver only
// try-locks, so a reader holding the lock delays a publication (to the next one) but never the
// driver; the last publication, when the thread ends, waits for the lock, so the final counts
// are never lost.

#include <chrono>
#include <mutex>

namespace lrodom::drivers::io {

template <typename Stats>
class PublishedStats {
 public:
  // Copying the counters costs kilobytes: a few times a second is enough for a supervisor.
  static constexpr std::chrono::milliseconds kPeriod{50};

  // Whether publish_now_and_then would publish now: the caller collects its counters only then.
  bool due() const noexcept { return std::chrono::steady_clock::now() - last_ >= kPeriod; }

  // Only if no reader holds the lock right now; the next due() is kPeriod after a success.
  void publish_now_and_then(const Stats& local) noexcept {
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    last_ = std::chrono::steady_clock::now();
    shared_ = local;
  }

  // Always: the thread's last word.
  void publish_final(const Stats& local) noexcept {
    const std::lock_guard lock(mutex_);
    shared_ = local;
  }

  Stats read() const {
    const std::lock_guard lock(mutex_);
    return shared_;
  }

 private:
  std::chrono::steady_clock::time_point last_{};
  mutable std::mutex mutex_;
  Stats shared_{};
};

}  // namespace lrodom::drivers::io
