#pragma once
// `lrodom-bench lio --scans-csv FILE`: one row per scan of what the odometry reported, for
// finding out why a run went wrong (the statuses, the velocity updates used, how well the points
// constrained the position, the estimated body velocity).

#include <cstdio>
#include <memory>
#include <string>

#include "core/common/time.hpp"
#include "core/lio/lio_output.hpp"

namespace lrodom::bench {

class ScanLog {
 public:
  // An empty path writes nothing. Throws std::runtime_error when the file cannot be created.
  explicit ScanLog(const std::string& path);
  // One row; time_ns is the scan's end on the run's true clock.
  void write(core::TimeNs time_ns, const core::LioOutput& out);

 private:
  struct Close {
    void operator()(std::FILE* f) const noexcept { std::fclose(f); }
  };
  std::unique_ptr<std::FILE, Close> file_;
  std::string path_;
};

}  // namespace lrodom::bench
