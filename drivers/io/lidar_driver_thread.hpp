#pragma once
// The live LiDAR path: a named thread that reads Velodyne data (and position) datagrams from UDP
// sockets, assembles revolutions in place in ring slots and publishes them to the consumer. A
// full ring drops the newest scan, counted; the sockets' own buffers absorb short stalls.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "core/common/lidar_scan.hpp"
#include "core/common/spsc_ring.hpp"
#include "drivers/io/published_stats.hpp"
#include "drivers/io/udp_socket_source.hpp"
#include "drivers/velodyne/scan_assembler.hpp"

namespace lrodom::drivers::io {

using LidarScanRing = core::SpscRing<core::LidarScan>;

struct LidarDriverConfig {
  UdpSourceConfig data;                     // set port to 2368 for a real sensor
  std::optional<UdpSourceConfig> position;  // port 8308; nullopt: do not listen
  velodyne::ScanAssemblerConfig assembler;
  int poll_timeout_ms = 100;                // bounds how long stop() waits for the thread
  std::string thread_name = "lrodom-lidar";  // at most 15 characters (Linux limit)
};

// A copy of the driver's counters, taken at some moment while it runs.
struct LidarDriverStats {
  UdpSourceCounters data_socket;
  UdpSourceCounters position_socket;
  velodyne::ScanAssemblerStats assembler;
  std::uint64_t position_packets = 0;
  std::uint64_t position_malformed = 0;
  std::uint8_t last_pps_status = 0;  // velodyne::PpsStatus of the last position packet
  std::uint64_t loop_iterations = 0;  // advances while the thread is alive (a heartbeat)
  // poll() or a socket read failed (not a timeout, not a signal): the loop waited one poll
  // timeout before trying again, so a broken socket costs no CPU.
  std::uint64_t wait_errors = 0;
  bool stopped = false;  // the thread has ended; these are its final counts
};

class LidarDriverThread {
 public:
  // Opens the sockets. Scans are assembled in the ring's slots (all of one capacity), so
  // assembler.scan_capacity must not exceed it; 0 takes the slots' capacity. Returns nullptr
  // and sets `error` when that does not hold or a socket cannot be opened.
  static std::unique_ptr<LidarDriverThread> open(const LidarDriverConfig& config,
                                                 LidarScanRing& ring, std::string& error);
  ~LidarDriverThread();
  LidarDriverThread(const LidarDriverThread&) = delete;
  LidarDriverThread& operator=(const LidarDriverThread&) = delete;

  void start();
  // Asks the thread to finish, waits for it, and publishes the revolution in progress.
  void stop();

  // Safe from any thread.
  LidarDriverStats stats() const;
  std::uint16_t data_port() const noexcept { return data_.info().local_port; }

 private:
  class RingSink : public velodyne::ScanSink {
   public:
    explicit RingSink(LidarScanRing& ring) : ring_(ring) {}
    core::LidarScan* begin_scan() noexcept override { return ring_.try_claim(); }
    void publish_scan() noexcept override { ring_.commit(); }

   private:
    LidarScanRing& ring_;
  };

  LidarDriverThread(const LidarDriverConfig& config, LidarScanRing& ring, UdpSocketSource data,
                    std::optional<UdpSocketSource> position);
  void run() noexcept;
  // Both return false when the socket read failed.
  bool drain_data() noexcept;
  bool drain_position() noexcept;
  void collect_stats() noexcept;  // the sockets' and the assembler's counters into local_stats_


  LidarDriverConfig config_;
  RingSink sink_;
  UdpSocketSource data_;
  std::optional<UdpSocketSource> position_;
  velodyne::ScanAssembler assembler_;
  std::unique_ptr<std::array<ReceivedDatagram, kMaxBatch>> batch_;
  LidarDriverStats local_stats_;

  // Relaxed: a flag with no data attached; the thread sees it within one poll timeout.
  std::atomic<bool> stop_requested_{false};
  PublishedStats<LidarDriverStats> published_;
  std::thread thread_;
};

}  // namespace lrodom::drivers::io
