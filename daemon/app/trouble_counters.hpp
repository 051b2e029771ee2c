#pragma once
// The runtime's counters of bad input and lost data, by name, for the counter log.

#include <cstdint>
#include <functional>
#include <string_view>

#include "daemon/runtime/runtime.hpp"

namespace lrodom::daemon {

// Calls f(name, total) for every counter of trouble in `s`.
void for_each_trouble_counter(const RuntimeSummary& s,
                              const std::function<void(std::string_view, std::uint64_t)>& f);

}  // namespace lrodom::daemon
