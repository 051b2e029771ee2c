#pragma once
// Paces a replayed capture by its recorded times: speed 0 delivers everything as fast as it is
// read; speed 1 as it was recorded (the first item at once), 2 twice as fast, and so on. After a
// stall (back-pressure from a full ring, a descheduled thread) pacing resumes from the late item
// rather than bursting through everything overdue. Shared by the candump and the pcap sources.

#include <chrono>
#include <optional>

#include "core/common/time.hpp"

namespace lrodom::drivers::io {

class ReplayPacer {
 public:
  // Throws std::invalid_argument for a speed not 0 or in [0.01, 1000]; `what` names the
  // setting in the message.
  ReplayPacer(double speed, const char* what);

  // How long until an item recorded at `log_time` is due; zero when it is (within a millisecond:
  // items go in slices, not a wake-up each). The first call anchors the pacing there and now.
  std::chrono::nanoseconds until_due(core::TimeNs log_time) noexcept;

  // Sleeps until the item is due, at most timeout_ms (negative: as long as it takes). Returns
  // whether it is due now.
  bool wait_until_due(core::TimeNs log_time, int timeout_ms) noexcept;

  double speed() const noexcept { return speed_; }

 private:
  double speed_;
  // The log time that was due at anchor_wall_time_: the first item, or the last late one.
  std::optional<core::TimeNs> anchor_log_time_;
  std::chrono::steady_clock::time_point anchor_wall_time_{};
};

}  // namespace lrodom::drivers::io
