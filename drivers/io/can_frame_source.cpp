#include "drivers/io/can_frame_source.hpp"

#include <poll.h>

#include <cerrno>
#include <ctime>
#include <stdexcept>
#include <thread>

#include "drivers/io/socket_options.hpp"

namespace lrodom::drivers::io {
namespace {

std::uint8_t bus_bit(const SocketCanSource& s) noexcept {
  return static_cast<std::uint8_t>(1u << s.config().bus);
}

}  // namespace

SocketCanFrameSource::SocketCanFrameSource(SocketCanSource source)
    : SocketCanFrameSource([&] {
        std::vector<SocketCanSource> one;
        one.push_back(std::move(source));
        return one;
      }()) {}

SocketCanFrameSource::SocketCanFrameSource(std::vector<SocketCanSource> sources)
    : sources_(std::move(sources)) {
  if (sources_.empty() || sources_.size() > can::kMaxBuses) {
    throw std::invalid_argument("SocketCAN: " + std::to_string(sources_.size()) +
                                " buses (1.." + std::to_string(can::kMaxBuses) + ")");
  }
  std::array<bool, can::kMaxBuses> taken{};
  for (const SocketCanSource& s : sources_) {
    const std::uint8_t bus = s.config().bus;
    if (bus >= can::kMaxBuses || taken[bus]) {
      throw std::invalid_argument("SocketCAN: bus " + std::to_string(bus) +
                                  (bus >= can::kMaxBuses ? " out of range" : " given twice"));
    }
    taken[bus] = true;
  }
}

CanSourceRead SocketCanFrameSource::read(std::span<can::CanFrame> out, int timeout_ms) noexcept {
  return sources_.size() == 1 ? read_one(out, timeout_ms) : read_several(out, timeout_ms);
}

CanSourceRead SocketCanFrameSource::read_one(std::span<can::CanFrame> out,
                                             int timeout_ms) noexcept {
  SocketCanSource& source = sources_[0];
  const CanReceiveResult r = source.receive_batch(out, timeout_ms);
  const std::uint8_t drained = r.drained ? bus_bit(source) : 0;
  if (r.status == CanReceiveStatus::kOk) return {CanSourceStatus::kFrames, r.count, drained};
  // A receive error returns at once and may persist (ENOMEM, a broken descriptor): wait out the
  // timeout so the thread never spins. Timeouts, signals and a downed interface have waited
  // already. The source counts them all.
  if (r.status == CanReceiveStatus::kError && timeout_ms > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
  }
  return {CanSourceStatus::kIdle, 0, drained};
}

CanSourceRead SocketCanFrameSource::read_several(std::span<can::CanFrame> out,
                                                 int timeout_ms) noexcept {
  std::size_t count = 0;
  std::uint8_t drained = 0;
  bool failed = false;
  const auto take = [&](SocketCanSource& s) {
    const CanReceiveResult r = s.receive_batch(out.subspan(count), 0);
    if (r.status == CanReceiveStatus::kOk) count += static_cast<std::size_t>(r.count);
    if (r.drained) drained |= bus_bit(s);
    failed = failed || r.status == CanReceiveStatus::kError;
  };
  // A bus that is down: a reopen attempt if its backoff allows (and its frames, if it opens).
  for (SocketCanSource& s : sources_) {
    if (s.interface_down() && count < out.size()) take(s);
  }
  std::array<pollfd, can::kMaxBuses> waiters{};
  std::array<std::size_t, can::kMaxBuses> source_of{};
  std::size_t open = 0;
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    if (sources_[i].interface_down()) continue;
    waiters[open] = {sources_[i].fd(), POLLIN, 0};
    source_of[open++] = i;
  }
  if (open == 0) {
    // Every bus down: their reopen attempts come at the next reads.
    if (count == 0 && timeout_ms > 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    }
    return {count > 0 ? CanSourceStatus::kFrames : CanSourceStatus::kIdle,
            static_cast<int>(count), drained};
  }
  const int ready = ::poll(waiters.data(), open, count > 0 ? 0 : timeout_ms);
  if (ready < 0 && errno != EINTR) {
    ++wait_errors_;
    failed = true;
  } else if (ready >= 0) {
    // A socket poll found with nothing to read has nothing waiting.
    for (std::size_t w = 0; w < open; ++w) {
      if (waiters[w].revents == 0) drained |= bus_bit(sources_[source_of[w]]);
    }
    for (std::size_t k = 0; k < sources_.size() && count < out.size(); ++k) {
      const std::size_t i = (first_ + k) % sources_.size();
      for (std::size_t w = 0; w < open; ++w) {
        if (source_of[w] == i && waiters[w].revents != 0) take(sources_[i]);
      }
    }
    first_ = (first_ + 1) % sources_.size();
  }
  // As with one bus: a persistent error must not make the thread spin.
  if (count == 0 && failed && timeout_ms > 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
  }
  return {count > 0 ? CanSourceStatus::kFrames : CanSourceStatus::kIdle, static_cast<int>(count),
          drained};
}

void SocketCanFrameSource::copy_counters(CanSourceCounters& out) const noexcept {
  for (const SocketCanSource& s : sources_) out.sockets[s.config().bus] = s.counters();
  out.wait_errors = wait_errors_;
}

CandumpFrameSource::CandumpFrameSource(std::unique_ptr<capture::CandumpReader> reader,
                                       double speed, bool stamp_on_delivery,
                                       std::shared_ptr<ReplayClock> clock)
    : reader_(std::move(reader)), pacer_(speed, "replay.speed", std::move(clock)),
      stamp_on_delivery_(stamp_on_delivery) {
  if (!reader_) throw std::invalid_argument("replay: no candump reader");
}

CanSourceRead CandumpFrameSource::read(std::span<can::CanFrame> out, int timeout_ms) noexcept {
  if (ended_) return {CanSourceStatus::kEnd, 0};
  const int count = pacer_.hand_over(
      held_, out.size(), timeout_ms,
      [&](can::CanFrame& frame) {
        const capture::CandumpReadStatus s = reader_->next(frame);
        ended_ = s != capture::CandumpReadStatus::kFrame;
        failed_ = s == capture::CandumpReadStatus::kError;
        return !ended_;
      },
      [](const can::CanFrame& frame) { return frame.time_ns; },
      [&](const can::CanFrame& frame, std::size_t i) {
        out[i] = frame;
        if (stamp_on_delivery_) out[i].time_ns = detail::clock_now(CLOCK_REALTIME);
      });
  // One stream in time order for every bus: all that is due has been handed over unless the
  // batch filled.
  constexpr std::uint8_t kEveryBus = 0xFF;
  if (count < 0) return {CanSourceStatus::kIdle, 0, kEveryBus};
  if (count == 0 && ended_) return {CanSourceStatus::kEnd, 0, kEveryBus};
  return {CanSourceStatus::kFrames, count,
          static_cast<std::size_t>(count) < out.size() ? kEveryBus : std::uint8_t{0}};
}

void CandumpFrameSource::copy_counters(CanSourceCounters& out) const noexcept {
  out.replay = reader_->stats();
  out.replay_failed = failed_;
}

}  // namespace lrodom::drivers::io
