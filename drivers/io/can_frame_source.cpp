#include "drivers/io/can_frame_source.hpp"

#include <ctime>
#include <stdexcept>
#include <thread>

#include "drivers/io/socket_options.hpp"

namespace lrodom::drivers::io {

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
                                       double speed, bool stamp_on_delivery)
    : reader_(std::move(reader)), pacer_(speed, "replay.speed"),
      stamp_on_delivery_(stamp_on_delivery) {
  if (!reader_) throw std::invalid_argument("replay: no candump reader");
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
      held_ = frame;
    }
    if (pacer_.until_due(held_->time_ns).count() > 0) {
      // Hand over what is due now; otherwise sleep until the frame is due, within the timeout.
      if (count > 0) break;
      if (!pacer_.wait_until_due(held_->time_ns, timeout_ms)) return {CanSourceStatus::kIdle, 0};
    }
    out[static_cast<std::size_t>(count)] = *held_;
    if (stamp_on_delivery_) {
      out[static_cast<std::size_t>(count)].time_ns = detail::clock_now(CLOCK_REALTIME);
    }
    ++count;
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
