#pragma once
// A run's captures replayed in time order in one thread, for evaluation: LiDAR scans from the
// pcap through the project's Velodyne driver, radar scans and IMU samples from the candump log
// through its CAN dispatcher, handed on in the order the core's input merger gives (the
// watermark of DESIGN.md): next() reads the captures only as far as the merger needs and returns
// the next LiDAR scan once the CAN log has been read past its end plus a look-ahead, so that the
// radar cycle measured just before the scan's end, whose list is on the bus for tens of
// milliseconds more, is already there. Radar cycles and IMU samples go to the callbacks in the
// same order. Replays are deterministic: no threads, no clocks.
//
// The watermarks: the CAN log read up to time T holds every radar cycle measured and every IMU
// sample taken by T - drivers.can_lookahead_ns; the pcap read up to a packet holds every scan that ends
// before the scan assembler's bound on the ends still to come. A scan or cycle that comes after its stream's watermark
// passed it (a clock stepping back) is not handed on, and counted.

#include <array>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/common/imu_sample.hpp"
#include "core/common/lidar_scan.hpp"
#include "core/common/radar_scan.hpp"
#include "core/pipeline/input_merger.hpp"
#include "daemon/config/driver_settings.hpp"
#include "core/common/stream_watermark.hpp"
#include "drivers/capture/candump_reader.hpp"
#include "drivers/capture/pcap_udp_reader.hpp"
#include "drivers/io/can_dispatcher.hpp"
#include "drivers/velodyne/scan_assembler.hpp"

namespace lrodom::bench {

struct ReplayConfig {
  daemon::DriverSettings drivers;
  std::size_t radar_history = 8;                // radar scans kept, newest last
  core::TimeNs imu_history_ns = 2'000'000'000;  // IMU samples kept behind the newest
};

class SensorReplay {
 public:
  // Throws std::runtime_error naming the file when a capture cannot be opened.
  SensorReplay(const std::string& pcap_path, const std::string& can_path,
               const ReplayConfig& config);

  // The next LiDAR scan, valid until the next call; nullptr after the last. Radar cycles and IMU
  // samples keep coming (to the callbacks, and into the histories) while the LiDAR is silent.
  const core::LidarScan* next();

  // Called for every radar scan and IMU sample as the merger releases it, in time order.
  void on_radar(std::function<void(const core::RadarScan&)> f) { on_radar_ = std::move(f); }
  void on_imu(std::function<void(const core::ImuSample&)> f) { on_imu_ = std::move(f); }

  const std::deque<core::RadarScan>& radar_scans() const noexcept { return radar_; }
  const std::deque<core::ImuSample>& imu_samples() const noexcept { return imu_; }
  const drivers::velodyne::ScanAssemblerStats& lidar_stats() const noexcept {
    return assembler_->stats();
  }
  // Items that came after their stream's watermark had passed them, by stream.
  std::uint64_t late(core::InputStream stream) const noexcept {
    return watermarks_[static_cast<std::size_t>(stream)].late();
  }

 private:
  // Hands the assembler two scans in turn, so that the one being read stays intact while the
  // next one fills.
  class Sink : public drivers::velodyne::ScanSink {
   public:
    explicit Sink(std::size_t capacity)
        : scans_{core::LidarScan(capacity), core::LidarScan(capacity)} {}
    core::LidarScan* begin_scan() noexcept override { return &scans_[filling_ ^= 1]; }
    void publish_scan() noexcept override { ready_ = &scans_[filling_]; }
    const core::LidarScan* ready() const noexcept { return ready_; }
    void take() noexcept { ready_ = nullptr; }

   private:
    std::array<core::LidarScan, 2> scans_;
    std::size_t filling_ = 1;
    const core::LidarScan* ready_ = nullptr;
  };

  std::array<core::StreamView, core::kInputStreams> views() const;
  // Reads one pcap packet; false at the end (the open scan is then flushed).
  void read_pcap();
  // Reads one CAN frame; false at the end.
  void read_can();
  // Pushes a decoded item into its stream's queue unless it is late.
  template <typename Item>
  void push(core::InputStream stream, std::deque<Item>& queue, const Item& item, core::TimeNs key);
  void release_radar();
  void release_imu();

  ReplayConfig config_;
  std::unique_ptr<drivers::capture::PcapUdpReader> pcap_;
  std::unique_ptr<drivers::capture::CandumpReader> can_;
  Sink sink_;
  std::unique_ptr<drivers::velodyne::ScanAssembler> assembler_;
  std::vector<drivers::io::CanDispatcher> dispatchers_;  // by CanFrame::bus
  std::function<void(const core::RadarScan&)> on_radar_;
  std::function<void(const core::ImuSample&)> on_imu_;
  bool pcap_done_ = false;
  bool can_done_ = false;
  core::InputMerger merger_{config_.drivers.scan_wait_ns};
  std::array<core::StreamWatermark, core::kInputStreams> watermarks_;
  std::deque<core::RadarScan> radar_queue_;  // decoded, not yet released
  std::deque<core::ImuSample> imu_queue_;
  std::deque<core::RadarScan> radar_;        // released: the histories
  std::deque<core::ImuSample> imu_;
};

}  // namespace lrodom::bench
