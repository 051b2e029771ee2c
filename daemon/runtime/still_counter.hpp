#pragma once
// A count that should keep moving (a thread's heartbeat, a sensor's deliveries), watched from
// outside at times the watcher chooses: once it has not moved for `limit` while its source has
// not ended, it is still; it stops being still when it moves, or when its source ends. The
// supervisor's two watches (heartbeat_monitor.hpp, sensor_watch.hpp) are built on it.

#include <chrono>
#include <cstdint>
#include <optional>

namespace lrodom::daemon {

struct StillnessChange {
  bool still = false;  // it has just become still; false: it is no longer still
  bool ended = false;  // no longer still because its source ended, not because it moved
  std::chrono::nanoseconds still_for{0};  // how long it had not moved
};

class StillCounter {
 public:
  StillCounter() = default;
  StillCounter(std::chrono::nanoseconds limit, std::uint64_t count,
               std::chrono::steady_clock::time_point now)
      : limit_(limit), count_(count), moved_(now) {}

  // The count and whether its source has ended, read at `now`: the change, if any.
  std::optional<StillnessChange> update(std::uint64_t count, bool ended,
                                        std::chrono::steady_clock::time_point now) noexcept {
    const bool moved = count != count_;
    const auto still_for = std::chrono::duration_cast<std::chrono::nanoseconds>(now - moved_);
    if (moved) {
      count_ = count;
      moved_ = now;
    }
    const bool still = !moved && !ended && still_for >= limit_;
    if (still == still_) return std::nullopt;
    still_ = still;
    return StillnessChange{still, !still && !moved, still_for};
  }

  bool still() const noexcept { return still_; }
  std::chrono::nanoseconds limit() const noexcept { return limit_; }
  // When update() last saw the count change (or the counter was made).
  std::chrono::steady_clock::time_point moved_at() const noexcept { return moved_; }

 private:
  std::chrono::nanoseconds limit_{0};
  std::uint64_t count_ = 0;
  std::chrono::steady_clock::time_point moved_{};  // when update() last saw it change
  bool still_ = false;
};

}  // namespace lrodom::daemon
