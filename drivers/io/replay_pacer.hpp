#pragma once
// Paces a replayed capture by its recorded times: speed 0 delivers everything as fast as it is
// read; speed 1 as it was recorded (the first item at once), 2 twice as fast, and so on. After a
// stall (back-pressure from a full ring, a descheduled thread) pacing resumes from the late item
// rather than bursting through everything overdue. Shared by the candump and the pcap sources.
//
// Two captures of one run (the LiDAR's pcap, the CAN log) paced each from its own first item
// would be offset by the difference of their first times and by their start-up: the CAN stream
// 70 ms behind the LiDAR holds every scan in the core that long, waiting for its IMU samples. So
// the pacers of a run share one ReplayClock: one anchor for both, set by whichever item comes
// first and moved by either's late restart.

#include <chrono>
#include <cstddef>
#include <memory>
#include <mutex>
#include <optional>

#include "core/common/time.hpp"

namespace lrodom::drivers::io {

// The log time that was due at a wall time: the first item's, or the last late one's.
class ReplayClock {
 public:
  struct Anchor {
    core::TimeNs log_time;
    std::chrono::steady_clock::time_point wall_time;
  };
  // The anchor; set to (log_time, now) first. Any thread.
  Anchor anchor(core::TimeNs log_time, std::chrono::steady_clock::time_point now);
  void restart(core::TimeNs log_time, std::chrono::steady_clock::time_point now);

 private:
  std::mutex mutex_;
  std::optional<Anchor> anchor_;
};

class ReplayPacer {
 public:
  // Throws std::invalid_argument for a speed not 0 or in [0.01, 1000]; `what` names the
  // setting in the message. `clock`: the run's, shared with its other captures; null: its own.
  ReplayPacer(double speed, const char* what, std::shared_ptr<ReplayClock> clock = nullptr);

  // How long until an item recorded at `log_time` is due; zero when it is (within a millisecond:
  // items go in slices, not a wake-up each). The first call anchors the pacing there and now.
  std::chrono::nanoseconds until_due(core::TimeNs log_time) noexcept;

  // Sleeps until the item is due, at most timeout_ms (negative: as long as it takes). Returns
  // whether it is due now.
  bool wait_until_due(core::TimeNs log_time, int timeout_ms) noexcept;

  double speed() const noexcept { return speed_; }

  // The reading loop both replays share. Reads items one ahead with `next(Item&)` (false at the
  // capture's end) into `held`, and hands those due now to `emit(item, index)`, at most `room`;
  // when the first is not due yet it sleeps until it is, within timeout_ms. Returns how many it
  // emitted, or -1 when none came due within the timeout.
  template <typename Item, typename Next, typename TimeOf, typename Emit>
  int hand_over(std::optional<Item>& held, std::size_t room, int timeout_ms, Next next,
                TimeOf time_of, Emit emit) noexcept {
    std::size_t count = 0;
    while (count < room) {
      if (!held) {
        Item item;
        if (!next(item)) break;
        held = item;
      }
      if (until_due(time_of(*held)).count() > 0) {
        if (count > 0) break;  // hand over what is due now
        if (!wait_until_due(time_of(*held), timeout_ms)) return -1;
      }
      emit(*held, count++);
      held.reset();
    }
    return static_cast<int>(count);
  }

 private:
  double speed_;
  std::shared_ptr<ReplayClock> clock_;
};

}  // namespace lrodom::drivers::io
