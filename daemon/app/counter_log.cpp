#include "daemon/app/counter_log.hpp"

#include <spdlog/spdlog.h>

namespace lrodom::daemon {

void CounterLog::update(std::string_view what, std::uint64_t total, Clock::time_point now) {
  auto it = entries_.find(what);
  if (it == entries_.end()) it = entries_.emplace(std::string(what), Entry{}).first;
  Entry& e = it->second;
  if (total <= e.logged_total) return;
  if (e.logged && now - e.last_log < interval_) return;
  spdlog::warn("{}: {} more ({} in all)", what, total - e.logged_total, total);
  e.logged_total = total;
  e.last_log = now;
  e.logged = true;
}

}  // namespace lrodom::daemon
