#pragma once
// Delays between attempts to reopen a device that went away: they double from an initial delay
// up to a cap, so a cable pulled for an hour costs one attempt per cap interval, while a short
// interface restart is noticed within the initial delay.

#include <algorithm>

#include "core/common/time.hpp"

namespace lrodom::drivers::io {

class ReopenBackoff {
 public:
  // A non-positive initial delay becomes 1 ns and a cap below it becomes the initial delay, so
  // delays always grow and never spin.
  constexpr ReopenBackoff(core::TimeNs initial_ns, core::TimeNs max_ns) noexcept
      : initial_ns_(std::max<core::TimeNs>(initial_ns, 1)),
        max_ns_(std::max(max_ns, initial_ns_)),
        next_ns_(initial_ns_) {}

  // The delay before the next attempt; the one after it will be twice as long, up to the cap.
  constexpr core::TimeNs next_delay_ns() noexcept {
    const core::TimeNs delay = next_ns_;
    next_ns_ = next_ns_ > max_ns_ / 2 ? max_ns_ : 2 * next_ns_;
    return delay;
  }

  // After a successful reopen: the next loss starts again from the initial delay.
  constexpr void reset() noexcept { next_ns_ = initial_ns_; }

 private:
  core::TimeNs initial_ns_;
  core::TimeNs max_ns_;
  core::TimeNs next_ns_;
};

}  // namespace lrodom::drivers::io
