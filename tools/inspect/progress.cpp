#include "tools/inspect/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace lrodom::tools {

Progress::Progress(std::uint64_t total, std::uint64_t min_total)
    : total_(total), enabled_(total >= min_total && total > 0), terminal_(isatty(STDERR_FILENO)) {}

void Progress::update(std::uint64_t done) {
  if (!enabled_) return;
  const double fraction = static_cast<double>(done) / static_cast<double>(total_);
  if (terminal_) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ < std::chrono::milliseconds(250)) return;
    last_draw_ = now;
    std::fprintf(stderr, "\r%5.1f%% (%.1f of %.1f MiB)", 100.0 * fraction,
                 static_cast<double>(done) / (1 << 20), static_cast<double>(total_) / (1 << 20));
    return;
  }
  const int decile = static_cast<int>(fraction * 10.0);
  if (decile == last_decile_) return;
  last_decile_ = decile;
  std::fprintf(stderr, "read %d%%\n", decile * 10);
}

void Progress::finish() {
  if (enabled_ && terminal_) std::fprintf(stderr, "\r%40s\r", "");
}

}  // namespace lrodom::tools
