#include "daemon/runtime/status_window.hpp"

#include <algorithm>
#include <cmath>

namespace lrodom::daemon {
namespace {

constexpr const char* kStageNames[] = {"radar", "select", "lio", "core", "scan_to_output"};

// Nearest-rank quantile of `v` (reordered), in ms.
double quantile_ms(std::vector<core::TimeNs>& v, double q) {
  const auto rank = static_cast<std::size_t>(
      std::max(1.0, std::ceil(q * static_cast<double>(v.size()))));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank - 1), v.end());
  return 1e-6 * static_cast<double>(v[rank - 1]);
}

}  // namespace

StatusWindow::StatusWindow() {
  // A second of scans at up to 20 Hz, with room: no allocation in the common case.
  for (auto& t : times_) t.reserve(64);
}

void StatusWindow::add(const CoreOutput& out, OdometryMode mode, core::TimeNs scan_to_output_ns) {
  times_[kRadar].push_back(out.stages.radar_ns);
  times_[kSelect].push_back(out.stages.select_ns);
  times_[kLio].push_back(out.stages.lio_ns);
  times_[kCore].push_back(out.core_ns);
  if (scan_to_output_ns > 0) times_[kScanToOutput].push_back(scan_to_output_ns);
  stamp_ns_ = out.lio.time_ns;
  ++scans_;
  mode_ = mode;
  match_ratio_ = out.match_ratio;
  points_removed_ = out.points_removed;
}

StatusReport StatusWindow::report(const SupervisorStatus& supervisor) {
  return build(supervisor, true);
}

StatusReport StatusWindow::snapshot(const SupervisorStatus& supervisor) {
  return build(supervisor, false);
}

StatusReport StatusWindow::build(const SupervisorStatus& supervisor, bool new_window) {
  StatusReport r;
  r.stamp_ns = stamp_ns_;
  r.mode = static_cast<std::uint8_t>(mode_);
  r.mode_name = core::name_of<OdometryMode>(kOdometryModeNames, mode_);
  r.match_ratio = match_ratio_;
  r.points_removed = points_removed_;
  r.scans = scans_;
  const auto now = std::chrono::steady_clock::now();
  const double window_s = std::chrono::duration<double>(now - window_start_).count();
  r.scans_per_s = window_s > 0.0 ? static_cast<double>(times_[kCore].size()) / window_s : 0.0;
  if (new_window) window_start_ = now;
  for (std::size_t s = 0; s < kStages; ++s) {
    std::vector<core::TimeNs>& t = times_[s];
    StageLatency l{kStageNames[s], 0.0, 0.0, static_cast<std::uint32_t>(t.size())};
    if (!t.empty()) {
      l.p50_ms = quantile_ms(t, 0.5);
      l.p99_ms = quantile_ms(t, 0.99);
    }
    r.latencies.push_back(std::move(l));
    if (new_window) t.clear();
  }
  r.supervisor = supervisor;
  return r;
}

}  // namespace lrodom::daemon
