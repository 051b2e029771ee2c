#pragma once
// The publisher thread: takes every output the core hands on and passes it on: to DDS (the
// odometry and tf, dds_output.hpp) and to --tum-out, a TUM trajectory of the valid poses, each
// line flushed as written so a stopped run leaves a whole file. The only thread that calls
// dds_write, and the only one that may allocate while running (Cyclone's buffers, the file's).
//
// It ends once the core has finished and the ring is empty, or at stop().

#include <fstream>
#include <string>

#include "daemon/dds/dds_output.hpp"
#include "daemon/runtime/core_thread.hpp"
#include "daemon/runtime/odometry_mode.hpp"
#include "drivers/io/published_stats.hpp"
#include "drivers/io/worker_thread.hpp"

namespace lrodom::daemon {

struct PublisherStats {
  std::uint64_t outputs = 0;      // taken from the ring
  std::uint64_t poses_written = 0;  // valid ones, to --tum-out
  std::uint64_t write_errors = 0;   // the file could not be written (disk full): counted, kept on
  DdsOutputStats dds;
  OdometryMode mode = OdometryMode::kInitialising;  // of the last output
  std::uint64_t mode_changes = 0;
  bool stopped = false;
};

class PublisherThread {
 public:
  // `dds` null: no DDS output; `tum_path` empty: no file. Throws std::runtime_error when the
  // file cannot be created.
  PublisherThread(PoseRing& poses, const CoreThread& core, DdsOutput* dds,
                  const std::string& tum_path);
  ~PublisherThread();
  PublisherThread(const PublisherThread&) = delete;
  PublisherThread& operator=(const PublisherThread&) = delete;

  void start();
  void stop();  // ends the thread after what is in the ring now
  void join();  // waits for it to end by itself (the core finished, the ring drained)

  PublisherStats stats() const { return published_.read(); }
  // Its name and heartbeat for a supervisor; its handle for the daemon's scheduling.
  drivers::io::WorkerThread& worker() noexcept { return worker_; }

 private:
  void run() noexcept;
  void publish(const core::LioOutput& out) noexcept;
  // Logs each change of the odometry's mode, with its scan and time.
  void track_mode(const core::LioOutput& out) noexcept;

  PoseRing& poses_;
  const CoreThread& core_;
  DdsOutput* dds_;
  std::ofstream tum_;
  bool writing_tum_ = false;
  PublisherStats local_stats_;
  drivers::io::PublishedStats<PublisherStats> published_;
  drivers::io::WorkerThread worker_{"lrodom-publish"};  // last: ends before what it uses goes
};

}  // namespace lrodom::daemon
