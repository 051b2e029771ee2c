#pragma once
// The CAN path's thread: reads frames from one source (a SocketCAN bus live, or a candump log in
// replay), dispatches each bus's frames to its radar and IMU decoders, and pushes completed
// RadarScans and ImuSamples into their rings. Live, a full ring drops the newest item, counted;
// in replay the thread waits for room instead, so nothing is lost. With watermarks (the input
// merger's, core/common/stream_watermark.hpp) it keeps each stream in time order and says how
// far it is complete: the log read up to a frame at T holds every IMU sample taken by
// T - watermark_lookahead_ns, and every radar cycle measured by T - watermark_lookahead_ns; and
// the radar's bus read up to T (its frames come in order: one socket, or one interface of a log)
// holds every cycle measured by T - the radar's latency unless a cycle is being received, whose
// own time then holds the radar's watermark (a cycle's header comes its latency after its
// measurement, so none not yet begun can be older). A cycle still open after the look-ahead
// holds it no longer: it would be cut short and dropped anyway.

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/imu_sample.hpp"
#include "core/common/radar_scan.hpp"
#include "core/common/spsc_ring.hpp"
#include "core/common/stream_watermark.hpp"
#include "drivers/io/can_dispatcher.hpp"
#include "drivers/io/can_frame_source.hpp"
#include "drivers/io/published_stats.hpp"
#include "drivers/io/worker_thread.hpp"

namespace lrodom::drivers::io {

using RadarScanRing = core::SpscRing<core::RadarScan>;
using ImuSampleRing = core::SpscRing<core::ImuSample>;

struct CanDriverConfig {
  std::vector<CanBusConfig> buses;           // one dispatcher each; bus indices must be distinct
  bool wait_when_full = false;               // replay: back-pressure instead of dropping
  int poll_timeout_ms = 100;                 // bounds how long stop() waits for the thread
  std::string thread_name = "lrodom-can";    // at most 15 characters (Linux limit)
  // The longest a radar cycle's list is on the bus after its measurement (tens of ms), and an
  // IMU sample's frames after it was taken.
  core::TimeNs watermark_lookahead_ns = 60'000'000;
  // Live: each stream's watermark follows its own bus's frames, and the host clock while that
  // bus has nothing more waiting (frames are stamped on arrival), so a silent radar or IMU
  // holds nobody back. Off in a replay, whose times are the log's (one order over every bus).
  bool watermarks_follow_clock = false;
};

// The streams' watermarks the thread keeps, if any.
struct CanWatermarks {
  core::StreamWatermark* radar = nullptr;
  core::StreamWatermark* imu = nullptr;
};

struct CanBusStats {
  std::uint8_t bus = 0;
  CanDispatchStats dispatch;
  std::optional<smartmicro::RadarCycleStats> radar;
  std::optional<xsens::ImuAssemblerStats> imu;
};

// A copy of the driver's counters, taken at some moment while it runs.
struct CanDriverStats {
  std::array<CanBusStats, can::kMaxBuses> buses{};
  std::size_t bus_count = 0;
  std::uint64_t frames = 0;
  std::uint64_t frames_unknown_bus = 0;  // frames of a bus with no dispatcher
  std::uint64_t radar_scans = 0;         // pushed into the ring
  std::uint64_t radar_scans_dropped = 0;  // ring full (live)
  std::uint64_t imu_samples = 0;
  std::uint64_t imu_samples_dropped = 0;
  // Behind their stream's watermark (a clock stepped back, a cycle longer on the bus than the
  // look-ahead): not handed on.
  std::uint64_t radar_scans_late = 0;
  std::uint64_t imu_samples_late = 0;
  CanSourceCounters source;
  bool finished = false;              // a replay reached the end of its log
  bool stopped = false;               // the thread has ended; these are its final counts
};

class CanDriverThread {
 public:
  // Throws std::invalid_argument for a bad configuration (start-up only).
  CanDriverThread(const CanDriverConfig& config, std::unique_ptr<CanFrameSource> source,
                  RadarScanRing& radar_ring, ImuSampleRing& imu_ring,
                  CanWatermarks watermarks = {});
  ~CanDriverThread();
  CanDriverThread(const CanDriverThread&) = delete;
  CanDriverThread& operator=(const CanDriverThread&) = delete;

  void start();
  void stop();  // asks the thread to finish and waits for it
  // Instead of the thread, in the caller's (a single-threaded replay): one read of the source,
  // waiting at most timeout_ms, handled as the thread handles it. False once the source has
  // ended: the watermarks are then finished and the final counts published. With
  // wait_when_full a full ring would wait for ever: leave it off.
  bool step(int timeout_ms) noexcept;

  // Safe from any thread.
  CanDriverStats stats() const;
  // Its name and heartbeat for a supervisor; its handle for the daemon's scheduling.
  WorkerThread& worker() noexcept { return worker_; }

 private:
  void run() noexcept;
  bool read_once(int timeout_ms) noexcept;  // false: the source has ended
  void wind_up() noexcept;                  // the final counts
  void handle(const can::CanFrame& frame) noexcept;
  // Replay: the log has been read up to `frame`: what is complete by then.
  void advance_watermarks(const can::CanFrame& frame) noexcept;
  // Live, after a read: each stream's watermark from its own bus (drained: CanSourceRead's).
  void follow_buses(std::uint8_t drained) noexcept;
  // How far the radar's stream is complete with its bus read up to `bus_time`.
  core::TimeNs radar_complete_up_to(core::TimeNs bus_time) const noexcept;
  enum class Push : std::uint8_t { kPushed, kDropped, kLate, kStopped };
  template <typename Ring, typename Item>
  Push push(Ring& ring, const Item& item, core::StreamWatermark* watermark) noexcept;
  static void count(Push outcome, std::uint64_t& pushed, std::uint64_t& dropped,
                    std::uint64_t& late) noexcept;
  void collect_stats() noexcept;  // the dispatchers' and the source's counters into local_stats_


  CanDriverConfig config_;
  std::unique_ptr<CanFrameSource> source_;
  RadarScanRing& radar_ring_;
  ImuSampleRing& imu_ring_;
  CanWatermarks watermarks_;
  std::vector<CanDispatcher> dispatchers_;                 // built once, never resized
  std::array<CanDispatcher*, 256> dispatcher_of_bus_{};     // by CanFrame::bus
  std::unique_ptr<std::array<can::CanFrame, kMaxCanBatch>> batch_;
  CanDriverStats local_stats_;
  bool ended_ = false;  // step(): wound up
  // The buses the radar and the IMU are on, and their newest frame in the current read (live).
  std::optional<std::uint8_t> radar_bus_;
  std::optional<std::uint8_t> imu_bus_;
  std::optional<core::TimeNs> radar_bus_newest_;
  std::optional<core::TimeNs> imu_bus_newest_;

  PublishedStats<CanDriverStats> published_;
  WorkerThread worker_;  // last: the thread ends before the members it uses go
};

}  // namespace lrodom::drivers::io
