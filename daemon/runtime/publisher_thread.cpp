#include "daemon/runtime/publisher_thread.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <stdexcept>

#include "tools/eval/tum_trajectory.hpp"

namespace lrodom::daemon {
namespace {

// Poses come at 10 Hz: 2 ms of wait add nothing a subscriber would notice, and an idle publisher
// costs next to no CPU.
constexpr std::chrono::milliseconds kIdleWait{2};

}  // namespace

PublisherThread::PublisherThread(PoseRing& poses, const CoreThread& core, DdsOutput* dds,
                                 const std::string& tum_path)
    : poses_(poses), core_(core), dds_(dds) {
  if (tum_path.empty()) return;
  tum_.open(tum_path, std::ios::out | std::ios::trunc);
  if (!tum_) throw std::runtime_error(tum_path + ": cannot be written");
  writing_tum_ = true;
}

PublisherThread::~PublisherThread() { stop(); }

void PublisherThread::start() {
  worker_.start([this] { run(); });
}

void PublisherThread::stop() { worker_.stop(); }

void PublisherThread::join() { worker_.join(); }

void PublisherThread::run() noexcept {
  for (;;) {
    worker_.beat();
    // Read before the ring: once the core has finished, an empty ring stays empty.
    const bool core_finished = core_.finished();
    bool took = false;
    while (const core::LioOutput* out = poses_.try_front()) {
      publish(*out);
      poses_.release();
      took = true;
    }
    if (published_.due()) published_.publish_now_and_then(local_stats_);
    if (core_finished || worker_.stop_requested()) break;
    if (!took) std::this_thread::sleep_for(kIdleWait);
  }
  local_stats_.stopped = true;
  published_.publish_final(local_stats_);
}

void PublisherThread::track_mode(const core::LioOutput& out) noexcept {
  const OdometryMode mode = mode_of(out);
  if (mode == local_stats_.mode) return;
  const std::string_view from = core::name_of<OdometryMode>(kOdometryModeNames, local_stats_.mode);
  const std::string_view to = core::name_of<OdometryMode>(kOdometryModeNames, mode);
  spdlog::info("odometry mode: {} -> {} at scan {} ({:.3f} s)", from, to, out.sequence,
               1e-9 * static_cast<double>(out.time_ns));
  local_stats_.mode = mode;
  ++local_stats_.mode_changes;
}

void PublisherThread::publish(const core::LioOutput& out) noexcept {
  ++local_stats_.outputs;
  track_mode(out);
  if (dds_ != nullptr) dds_->publish(out, local_stats_.dds);
  if (!writing_tum_ || !out.valid) return;
  eval::write_tum_pose(tum_, {out.time_ns, out.position, out.orientation});
  // Flushed per pose: a run stopped at any moment leaves whole lines.
  tum_.flush();
  if (tum_) {
    ++local_stats_.poses_written;
  } else {
    ++local_stats_.write_errors;
    tum_.clear();
  }
}

}  // namespace lrodom::daemon
