#include "daemon/runtime/heartbeat_monitor.hpp"

#include <algorithm>

namespace lrodom::daemon {

void HeartbeatMonitor::watch(const drivers::io::WorkerThread& thread,
                             std::chrono::steady_clock::time_point now) {
  watched_.push_back({&thread, StillCounter(stall_after_, thread.heartbeat(), now)});
}

std::vector<HeartbeatChange> HeartbeatMonitor::check(std::chrono::steady_clock::time_point now) {
  std::vector<HeartbeatChange> changes;
  for (Watched& w : watched_) {
    if (const auto c = w.heartbeat.update(w.thread->heartbeat(), w.thread->ended(), now)) {
      changes.push_back({w.thread->name(), c->still, c->ended, c->still_for});
    }
  }
  return changes;
}

bool HeartbeatMonitor::all_alive() const noexcept {
  return std::none_of(watched_.begin(), watched_.end(), [](const Watched& w) { return w.heartbeat.still(); });
}

}  // namespace lrodom::daemon
