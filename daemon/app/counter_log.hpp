#pragma once
// Counters, not floods: each kind of trouble (bad packets, dropped scans, late inputs) is logged
// as a warning when its counter first moves, then at most once per interval while it keeps
// moving, with how many came since and in all.

#include <chrono>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace lrodom::daemon {

class CounterLog {
 public:
  using Clock = std::chrono::steady_clock;
  explicit CounterLog(std::chrono::seconds interval = std::chrono::seconds(10))
      : interval_(interval) {}

  // `what` names the counter ("lidar: packets with a bad azimuth"); `total` its value now.
  void update(std::string_view what, std::uint64_t total, Clock::time_point now);

 private:
  struct Entry {
    std::uint64_t logged_total = 0;
    Clock::time_point last_log{};
    bool logged = false;
  };
  std::chrono::seconds interval_;
  std::map<std::string, Entry, std::less<>> entries_;
};

}  // namespace lrodom::daemon
