#include "daemon/runtime/heartbeat_monitor.hpp"

#include <algorithm>

namespace lrodom::daemon {

void HeartbeatMonitor::watch(const drivers::io::WorkerThread& thread,
                             std::chrono::steady_clock::time_point now) {
  watched_.push_back({&thread, thread.heartbeat(), now, false});
}

std::vector<HeartbeatChange> HeartbeatMonitor::check(std::chrono::steady_clock::time_point now) {
  std::vector<HeartbeatChange> changes;
  for (Watched& w : watched_) {
    const std::uint64_t beat = w.thread->heartbeat();
    const bool moved = beat != w.heartbeat;
    const auto still_for = now - w.moved;
    if (moved) {
      w.heartbeat = beat;
      w.moved = now;
    }
    const bool stalled = !moved && !w.thread->ended() && still_for >= stall_after_;
    if (stalled != w.stalled) {
      changes.push_back({w.thread->name(), stalled, !stalled && !moved,
                         std::chrono::duration_cast<std::chrono::nanoseconds>(still_for)});
      w.stalled = stalled;
    }
  }
  return changes;
}

bool HeartbeatMonitor::all_alive() const noexcept {
  return std::none_of(watched_.begin(), watched_.end(), [](const Watched& w) { return w.stalled; });
}

}  // namespace lrodom::daemon
