#pragma once
// A progress line on stderr for long reads: only for large inputs, at most a few times per
// second, overwritten in place on a terminal and one line per 10 percent otherwise.

#include <chrono>
#include <cstdint>

namespace lrodom::tools {

class Progress {
 public:
  // `total` bytes; nothing is shown below `min_total`.
  Progress(std::uint64_t total, std::uint64_t min_total = 16u << 20);
  void update(std::uint64_t done);
  // Clears the line (terminal) once the work is finished.
  void finish();

 private:
  std::uint64_t total_;
  bool enabled_;
  bool terminal_;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace lrodom::tools
