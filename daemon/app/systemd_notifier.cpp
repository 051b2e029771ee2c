#include "daemon/app/systemd_notifier.hpp"

#include <systemd/sd-daemon.h>

#include <cstdlib>

namespace lrodom::daemon {

SystemdNotifier::SystemdNotifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  active_ = socket != nullptr && *socket != '\0';
  std::uint64_t usec = 0;
  // > 0 only when WATCHDOG_USEC is set and WATCHDOG_PID, if set, is this process.
  if (active_ && sd_watchdog_enabled(0, &usec) > 0 && usec > 0) {
    watchdog_ = std::chrono::microseconds(usec);
  }
}

void SystemdNotifier::send(const std::string& message) {
  if (active_) sd_notify(0, message.c_str());
}

void SystemdNotifier::ready(std::string_view status) {
  last_status_ = status;
  send("READY=1\nSTATUS=" + last_status_);
}

void SystemdNotifier::status(std::string_view status) {
  if (status == last_status_) return;
  last_status_ = status;
  send("STATUS=" + last_status_);
}

void SystemdNotifier::watchdog(bool healthy, Clock::time_point now) {
  if (!watchdog_ || !healthy) return;
  if (last_pet_ && now - *last_pet_ < *watchdog_ / 2) return;
  send("WATCHDOG=1");
  last_pet_ = now;
}

void SystemdNotifier::stopping(std::string_view status) {
  last_status_ = status;
  send("STOPPING=1\nSTATUS=" + last_status_);
}

bool SystemdNotifier::healthy(bool threads_alive, std::uint64_t overruns) noexcept {
  const bool within_budget = overruns == overruns_seen_;
  overruns_seen_ = overruns;
  return threads_alive && within_budget;
}

}  // namespace lrodom::daemon
