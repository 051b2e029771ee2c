#pragma once
// lrodomd's log: spdlog's default logger, to stderr with colours on a terminal, or in the
// journal's own format (priorities per line) when systemd started it (JOURNAL_STREAM is set).

#include "daemon/config/runtime_config.hpp"

namespace lrodom::daemon {

void set_up_logging(LogLevel level);

}  // namespace lrodom::daemon
