#pragma once
// lrodomd's side of systemd's notify protocol (sd_notify(3)), for Type=notify and WatchdogSec:
// READY=1 once everything is allocated and DDS is up, STATUS= with the odometry's mode, WATCHDOG=1
// only while the daemon is healthy (every thread's heartbeat advancing, no scan over the core's
// budget since the last one), STOPPING=1 on the way out. Without NOTIFY_SOCKET (not started by
// systemd) every call does nothing; without WATCHDOG_USEC there is no watchdog to pet.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace lrodom::daemon {

class SystemdNotifier {
 public:
  using Clock = std::chrono::steady_clock;

  // Reads the environment systemd sets (NOTIFY_SOCKET, WATCHDOG_USEC, WATCHDOG_PID).
  SystemdNotifier();

  bool active() const noexcept { return active_; }
  // The watchdog's timeout, when systemd runs one for this process.
  std::optional<std::chrono::microseconds> watchdog_timeout() const noexcept { return watchdog_; }

  void ready(std::string_view status);
  // Sent only when it differs from the last one.
  void status(std::string_view status);
  // Pets the watchdog at half its timeout while `healthy`; a daemon that stays unhealthy for the
  // timeout is killed and restarted by systemd (Restart=on-failure).
  void watchdog(bool healthy, Clock::time_point now);
  void stopping(std::string_view status);

  // Whether the daemon is healthy now: every thread alive and no new overrun since the last call.
  bool healthy(bool threads_alive, std::uint64_t overruns) noexcept;

 private:
  void send(const std::string& message);

  bool active_ = false;
  std::optional<std::chrono::microseconds> watchdog_;
  std::optional<Clock::time_point> last_pet_;
  std::string last_status_;
  std::uint64_t overruns_seen_ = 0;
};

}  // namespace lrodom::daemon
