#pragma once
// The LiDAR path's thread: reads Velodyne data (and position) datagrams from a source (the
// sensor's UDP sockets live, or a pcap in replay), assembles revolutions in place in ring slots
// and publishes them to the consumer. Live, a full ring drops the newest scan, counted, and the
// sockets' own buffers absorb short stalls; in replay the thread waits for room instead, so
// nothing is lost. With a watermark (the input merger's, core/common/stream_watermark.hpp) it
// keeps the stream in time order and says how far it is complete.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/common/lidar_scan.hpp"
#include "core/common/spsc_ring.hpp"
#include "core/common/stream_watermark.hpp"
#include "drivers/io/lidar_datagram_source.hpp"
#include "drivers/io/published_stats.hpp"
#include "drivers/io/udp_socket_source.hpp"
#include "drivers/io/worker_thread.hpp"
#include "drivers/velodyne/scan_assembler.hpp"

namespace lrodom::drivers::io {

using LidarScanRing = core::SpscRing<core::LidarScan>;

struct LidarDriverConfig {
  UdpSourceConfig data;                     // live: set port to 2368 for a real sensor
  std::optional<UdpSourceConfig> position;  // live: port 8308; nullopt: do not listen
  velodyne::ScanAssemblerConfig assembler;
  bool wait_when_full = false;               // replay: back-pressure instead of dropping
  // Live: after this long without a data packet the revolution in progress is published
  // (partial) and the watermark follows the host clock, so a silent LiDAR holds nobody back.
  // 0: never (a replay, whose times are the capture's).
  core::TimeNs silence_ns = 0;
  int poll_timeout_ms = 100;                 // bounds how long stop() waits for the thread
  std::string thread_name = "lrodom-lidar";  // at most 15 characters (Linux limit)
};

// A copy of the driver's counters, taken at some moment while it runs.
struct LidarDriverStats {
  LidarSourceCounters source;
  velodyne::ScanAssemblerStats assembler;
  std::uint64_t position_packets = 0;
  std::uint64_t position_malformed = 0;
  std::uint8_t last_pps_status = 0;  // velodyne::PpsStatus of the last position packet
  // Scans that ended before the watermark had already passed (the sensor's clock stepped back):
  // not handed on.
  std::uint64_t scans_late = 0;
  std::uint64_t silences = 0;  // live: times the data stopped for silence_ns
  bool finished = false;              // a replay reached the end of its capture
  bool stopped = false;               // the thread has ended; these are its final counts
};

class LidarDriverThread {
 public:
  // Live: opens the sockets of config.data and config.position. Returns nullptr and sets
  // `error` when a socket cannot be opened or the ring does not fit (below).
  static std::unique_ptr<LidarDriverThread> open(const LidarDriverConfig& config,
                                                 LidarScanRing& ring, std::string& error,
                                                 core::StreamWatermark* watermark = nullptr);
  // Any source (a replay, a test's). Scans are assembled in the ring's slots (all of one
  // capacity), so assembler.scan_capacity must not exceed it; 0 takes the slots' capacity.
  static std::unique_ptr<LidarDriverThread> create(const LidarDriverConfig& config,
                                                   std::unique_ptr<LidarDatagramSource> source,
                                                   LidarScanRing& ring, std::string& error,
                                                   core::StreamWatermark* watermark = nullptr);
  ~LidarDriverThread();
  LidarDriverThread(const LidarDriverThread&) = delete;
  LidarDriverThread& operator=(const LidarDriverThread&) = delete;

  void start();
  // Asks the thread to finish, waits for it, and publishes the revolution in progress.
  void stop();
  // Instead of the thread, in the caller's (a single-threaded replay): one read of the source,
  // waiting at most timeout_ms, handled as the thread handles it. False once the source has
  // ended: the revolution in progress is then published, the watermark finished and the final
  // counts published. With wait_when_full a full ring would wait for ever: leave it off.
  bool step(int timeout_ms) noexcept;

  // Safe from any thread.
  LidarDriverStats stats() const;
  // Its name and heartbeat for a supervisor; its handle for the daemon's scheduling.
  WorkerThread& worker() noexcept { return worker_; }
  // The live data socket's port as bound (0 for other sources).
  std::uint16_t data_port() const noexcept { return data_port_; }

 private:
  // Hands the assembler ring slots; keeps the stream behind the watermark.
  class RingSink : public velodyne::ScanSink {
   public:
    RingSink(LidarDriverThread& owner, LidarScanRing& ring) : owner_(owner), ring_(ring) {}
    core::LidarScan* begin_scan() noexcept override;
    void publish_scan() noexcept override;

   private:
    LidarDriverThread& owner_;
    LidarScanRing& ring_;
    core::LidarScan* slot_ = nullptr;
  };

  LidarDriverThread(const LidarDriverConfig& config, std::unique_ptr<LidarDatagramSource> source,
                    LidarScanRing& ring, core::StreamWatermark* watermark);
  void run() noexcept;
  bool read_once(int timeout_ms) noexcept;  // false: the source has ended
  void wind_up() noexcept;  // the open revolution, the watermark's end, the final counts
  void handle_position(const ReceivedDatagram& d) noexcept;
  void advance_watermark() noexcept;  // after each data packet
  void handle_silence() noexcept;     // after a read that brought no data packet
  void collect_stats() noexcept;      // the source's and the assembler's counters

  LidarDriverConfig config_;
  std::unique_ptr<LidarDatagramSource> source_;
  core::StreamWatermark* watermark_;
  std::uint16_t data_port_ = 0;
  RingSink sink_;
  velodyne::ScanAssembler assembler_;
  std::unique_ptr<std::array<ReceivedDatagram, kMaxBatch>> batch_;
  std::array<LidarPort, kMaxBatch> ports_{};
  core::TimeNs last_data_ns_ = 0;  // host time of the last data packet (or of the start)
  LidarDriverStats local_stats_;
  bool ended_ = false;  // step(): wound up

  PublishedStats<LidarDriverStats> published_;
  WorkerThread worker_;  // last: the thread ends before the members it uses go
};

}  // namespace lrodom::drivers::io
