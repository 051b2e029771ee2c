#include "drivers/io/can_frame_source.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <thread>

namespace lrodom::drivers::io {
namespace {

constexpr double kMinSpeed = 0.01;
constexpr double kMaxSpeed = 1000.0;
constexpr double kMaxWaitNs = 1e15;  // 11.6 days: longer pauses in a log are not waited out
// A frame this late restarts the pacing from itself.
constexpr std::chrono::milliseconds kLateSlack{50};

}  // namespace

CanSourceRead SocketCanFrameSource::read(std::span<can::CanFrame> out, int timeout_ms) noexcept {
  const CanReceiveResult r = source_.receive_batch(out, timeout_ms);
  if (r.status == CanReceiveStatus::kOk) return {CanSourceStatus::kFrames, r.count};
  // A receive error returns at once and may persist (ENOMEM, a broken descriptor): wait out the
  // timeout so the thread never spins. Timeouts, signals and a downed interface have waited
  // already. The source counts them all.
  if (r.status == CanReceiveStatus::kError && timeout_ms > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
  }
  return {CanSourceStatus::kIdle, 0};
}

void SocketCanFrameSource::copy_counters(CanSourceCounters& out) const noexcept {
  out.socket = source_.counters();
}

CandumpFrameSource::CandumpFrameSource(std::unique_ptr<capture::CandumpReader> reader,
                                       double speed)
    : reader_(std::move(reader)), speed_(speed) {
  if (!reader_) throw std::invalid_argument("replay: no candump reader");
  if (!(speed == 0.0 || (speed >= kMinSpeed && speed <= kMaxSpeed))) {
    throw std::invalid_argument("replay.speed: " + std::to_string(speed) +
                                " is not 0 (as fast as possible) or in [0.01, 1000]");
  }
}

std::chrono::nanoseconds CandumpFrameSource::until_due(const can::CanFrame& frame) noexcept {
  if (speed_ == 0.0 || !anchor_log_time_) return std::chrono::nanoseconds(0);
  // In double and clamped, so a log whose times jump by centuries cannot overflow.
  const double elapsed = std::clamp(
      static_cast<double>(frame.time_ns - *anchor_log_time_) / speed_, 0.0, kMaxWaitNs);
  const auto due = anchor_wall_time_ + std::chrono::nanoseconds(static_cast<std::int64_t>(elapsed));
  const auto wait = due - std::chrono::steady_clock::now();
  if (wait < -kLateSlack) {
    // Behind schedule (a stall, back-pressure): resume pacing from here instead of bursting
    // through everything overdue.
    anchor_log_time_ = frame.time_ns;
    anchor_wall_time_ = std::chrono::steady_clock::now();
    return std::chrono::nanoseconds(0);
  }
  return wait;
}

CanSourceRead CandumpFrameSource::read(std::span<can::CanFrame> out, int timeout_ms) noexcept {
  if (ended_) return {CanSourceStatus::kEnd, 0};
  int count = 0;
  while (count < static_cast<int>(out.size())) {
    if (!held_) {
      can::CanFrame frame;
      const capture::CandumpReadStatus s = reader_->next(frame);
      if (s != capture::CandumpReadStatus::kFrame) {
        ended_ = true;
        failed_ = s == capture::CandumpReadStatus::kError;
        break;
      }
      if (!anchor_log_time_) {
        anchor_log_time_ = frame.time_ns;
        anchor_wall_time_ = std::chrono::steady_clock::now();
      }
      held_ = frame;
    }
    const auto wait = until_due(*held_);
    if (wait.count() > 0) {
      // Hand over what is due now; otherwise sleep until the frame is due, within the timeout.
      if (count > 0) break;
      // A negative timeout ("forever") waits for the frame itself.
      const auto limit = timeout_ms < 0 ? wait : std::chrono::milliseconds(timeout_ms);
      std::this_thread::sleep_for(std::min<std::chrono::nanoseconds>(wait, limit));
      if (wait > limit) return {CanSourceStatus::kIdle, 0};
      continue;
    }
    out[static_cast<std::size_t>(count++)] = *held_;
    held_.reset();
  }
  if (count == 0 && ended_) return {CanSourceStatus::kEnd, 0};
  return {CanSourceStatus::kFrames, count};
}

void CandumpFrameSource::copy_counters(CanSourceCounters& out) const noexcept {
  out.replay = reader_->stats();
  out.replay_failed = failed_;
}

}  // namespace lrodom::drivers::io
