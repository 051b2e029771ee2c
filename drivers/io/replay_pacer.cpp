#include "drivers/io/replay_pacer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <thread>

namespace lrodom::drivers::io {
namespace {

constexpr double kMinSpeed = 0.01;
constexpr double kMaxSpeed = 1000.0;
constexpr double kMaxWaitNs = 1e15;  // 11.6 days: longer pauses in a log are not waited out
// An item this late restarts the pacing from itself.
constexpr std::chrono::milliseconds kLateSlack{50};
// An item due within this is due now: items come in slices of a millisecond rather than one
// wake-up each (a 1 Mbit/s CAN log brings 5,000 frames a second). Times are the log's, so only the
// delivery is a millisecond early, never a time stamp.
constexpr std::chrono::milliseconds kSlice{1};

}  // namespace

ReplayClock::Anchor ReplayClock::anchor(core::TimeNs log_time,
                                        std::chrono::steady_clock::time_point now) {
  const std::lock_guard lock(mutex_);
  if (!anchor_) anchor_ = Anchor{log_time, now};
  return *anchor_;
}

void ReplayClock::restart(core::TimeNs log_time, std::chrono::steady_clock::time_point now) {
  const std::lock_guard lock(mutex_);
  anchor_ = Anchor{log_time, now};
}

ReplayPacer::ReplayPacer(double speed, const char* what, std::shared_ptr<ReplayClock> clock)
    : speed_(speed), clock_(clock ? std::move(clock) : std::make_shared<ReplayClock>()) {
  if (!(speed == 0.0 || (speed >= kMinSpeed && speed <= kMaxSpeed))) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(speed) +
                                " is not 0 (as fast as possible) or in [0.01, 1000]");
  }
}

std::chrono::nanoseconds ReplayPacer::until_due(core::TimeNs log_time) noexcept {
  if (speed_ == 0.0) return std::chrono::nanoseconds(0);
  const auto now = std::chrono::steady_clock::now();
  const ReplayClock::Anchor a = clock_->anchor(log_time, now);
  // In double and clamped, so a log whose times jump by centuries cannot overflow.
  const double elapsed =
      std::clamp(static_cast<double>(log_time - a.log_time) / speed_, 0.0, kMaxWaitNs);
  const auto due = a.wall_time + std::chrono::nanoseconds(static_cast<std::int64_t>(elapsed));
  const auto wait = due - now;
  if (wait < -kLateSlack) {
    clock_->restart(log_time, now);
    return std::chrono::nanoseconds(0);
  }
  return wait <= kSlice ? std::chrono::nanoseconds(0) : wait;
}

bool ReplayPacer::wait_until_due(core::TimeNs log_time, int timeout_ms) noexcept {
  const auto wait = until_due(log_time);
  if (wait.count() <= 0) return true;
  const auto limit = timeout_ms < 0 ? wait : std::chrono::milliseconds(timeout_ms);
  std::this_thread::sleep_for(std::min<std::chrono::nanoseconds>(wait, limit));
  return wait <= limit;
}

}  // namespace lrodom::drivers::io
