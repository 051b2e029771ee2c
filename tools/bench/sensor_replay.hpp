#pragma once
// A run's captures replayed in time order in one thread, for evaluation: LiDAR scans from the
// pcap through the project's Velodyne driver, radar scans and IMU samples from the candump log
// through its CAN dispatcher. next() hands out the next complete LiDAR scan once the CAN log has
// been read up to the scan's end plus a look-ahead, so that the radar cycle measured just before
// the scan's end, whose list is on the bus for tens of milliseconds more, is already there.
// Replays are deterministic: no threads, no clocks.

#include <array>
#include <deque>
#include <functional>
#include <memory>
#include <string>

#include "core/common/imu_sample.hpp"
#include "core/common/lidar_scan.hpp"
#include "core/common/radar_scan.hpp"
#include "drivers/capture/candump_reader.hpp"
#include "drivers/capture/pcap_udp_reader.hpp"
#include "drivers/io/can_dispatcher.hpp"
#include "drivers/velodyne/scan_assembler.hpp"

namespace lrodom::bench {

struct ReplayConfig {
  drivers::velodyne::ScanAssemblerConfig lidar;
  std::uint16_t lidar_port = 2368;
  std::string can_interface = "can0";
  drivers::smartmicro::RadarCycleConfig radar;
  drivers::xsens::ImuSampleAssemblerConfig imu;
  core::TimeNs can_lookahead_ns = 60'000'000;
  std::size_t radar_history = 8;                // radar scans kept, newest last
  core::TimeNs imu_history_ns = 2'000'000'000;  // IMU samples kept behind the newest
};

class SensorReplay {
 public:
  // Throws std::runtime_error naming the file when a capture cannot be opened.
  SensorReplay(const std::string& pcap_path, const std::string& can_path,
               const ReplayConfig& config);

  // The next LiDAR scan, valid until the next call; nullptr after the last. The CAN log is read
  // along with the pcap, packet by packet, so radar cycles and IMU samples keep coming (to the
  // callbacks, and into the histories) while the LiDAR is silent.
  const core::LidarScan* next();

  // Called for every radar scan and IMU sample as the log is read, in time order.
  void on_radar(std::function<void(const core::RadarScan&)> f) { on_radar_ = std::move(f); }
  void on_imu(std::function<void(const core::ImuSample&)> f) { on_imu_ = std::move(f); }

  const std::deque<core::RadarScan>& radar_scans() const noexcept { return radar_; }
  const std::deque<core::ImuSample>& imu_samples() const noexcept { return imu_; }
  const drivers::velodyne::ScanAssemblerStats& lidar_stats() const noexcept {
    return assembler_->stats();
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
    const core::LidarScan* take() noexcept {
      const core::LidarScan* s = ready_;
      ready_ = nullptr;
      return s;
    }

   private:
    std::array<core::LidarScan, 2> scans_;
    std::size_t filling_ = 1;
    const core::LidarScan* ready_ = nullptr;
  };

  void read_can_until(core::TimeNs t);

  ReplayConfig config_;
  std::unique_ptr<drivers::capture::PcapUdpReader> pcap_;
  std::unique_ptr<drivers::capture::CandumpReader> can_;
  Sink sink_;
  std::unique_ptr<drivers::velodyne::ScanAssembler> assembler_;
  drivers::io::CanDispatcher dispatcher_;
  std::function<void(const core::RadarScan&)> on_radar_;
  std::function<void(const core::ImuSample&)> on_imu_;
  bool pcap_done_ = false;
  bool flushed_ = false;
  bool can_done_ = false;
  drivers::can::CanFrame pending_{};  // read from the log but past the last horizon
  bool has_pending_ = false;
  std::deque<core::RadarScan> radar_;
  std::deque<core::ImuSample> imu_;
};

}  // namespace lrodom::bench
