#pragma once
// The publisher's part of the status topic: each scan's stage times over the last second (their
// p50 and p99 when the status goes out), the scans counted and their rate, and the last scan's
// mode and selector figures.

#include <array>
#include <chrono>
#include <vector>

#include "daemon/dds/status_report.hpp"
#include "daemon/runtime/core_output.hpp"
#include "daemon/runtime/odometry_mode.hpp"

namespace lrodom::daemon {

class StatusWindow {
 public:
  StatusWindow();

  // One scan, with its scan-to-output latency (0: not known, left out).
  void add(const CoreOutput& out, OdometryMode mode, core::TimeNs scan_to_output_ns);

  // The report on what was added since the last one, with the supervisor's part; starts a new
  // window (the mode and figures of the last scan stay until the next).
  StatusReport report(const SupervisorStatus& supervisor);
  // The same report between the periodic ones (a change of mode): the window goes on, so the
  // next periodic report still covers its whole second.
  StatusReport snapshot(const SupervisorStatus& supervisor);

  OdometryMode mode() const noexcept { return mode_; }

 private:
  enum Stage : std::size_t { kRadar, kSelect, kLio, kCore, kScanToOutput, kStages };
  StatusReport build(const SupervisorStatus& supervisor, bool new_window);
  std::array<std::vector<core::TimeNs>, kStages> times_;
  core::TimeNs stamp_ns_ = 0;
  std::uint64_t scans_ = 0;
  std::chrono::steady_clock::time_point window_start_ = std::chrono::steady_clock::now();
  OdometryMode mode_ = OdometryMode::kInitialising;
  float match_ratio_ = 0.0f;
  std::uint32_t points_removed_ = 0;
};

}  // namespace lrodom::daemon
