#pragma once
// A run's captures replayed in time order in one thread, for lrodom-bench and the tests, through
// the daemon's own replay path without its threads: the pcap and the candump log opened as the
// daemon opens them (replay_sources.hpp), read by the daemon's LiDAR and CAN drivers stepped in
// this thread (LidarDriverThread::step, CanDriverThread::step: the same decoding, watermarks and
// refusal of what comes behind them), into the same rings, and taken out in the input merger's
// order as the core thread takes them. next() steps a driver only as far as the merger needs
// and returns the next LiDAR scan once the CAN log has been read past its end plus the
// look-ahead, so that the radar cycle measured just before the scan's end, whose list is on the
// bus for tens of milliseconds more, is already there. Radar cycles and IMU samples go to the
// callbacks in the same order. Deterministic: no threads, no clocks.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "core/common/imu_sample.hpp"
#include "core/common/lidar_scan.hpp"
#include "core/common/radar_scan.hpp"
#include "core/common/stream_watermark.hpp"
#include "core/pipeline/input_merger.hpp"
#include "daemon/config/driver_settings.hpp"
#include "drivers/io/can_driver_thread.hpp"
#include "drivers/io/lidar_driver_thread.hpp"

namespace lrodom::daemon {

class SingleThreadReplay {
 public:
  // Throws InputError naming the file when a capture cannot be opened.
  SingleThreadReplay(const std::string& pcap_path, const std::string& can_path,
                     const DriverSettings& drivers);

  // The next LiDAR scan, valid until the next call; nullptr after the last. Radar cycles and IMU
  // samples keep coming (to the callbacks) while the LiDAR is silent.
  const core::LidarScan* next();

  // Called for every radar scan and IMU sample as the merger releases it, in time order.
  void on_radar(std::function<void(const core::RadarScan&)> f) { on_radar_ = std::move(f); }
  void on_imu(std::function<void(const core::ImuSample&)> f) { on_imu_ = std::move(f); }

  // Items that came after their stream's watermark had passed them, by stream.
  std::uint64_t late(core::InputStream stream) const noexcept {
    return watermarks_[static_cast<std::size_t>(stream)].late();
  }
  // The drivers' counters (final once next() has returned nullptr).
  drivers::io::LidarDriverStats lidar_stats() const { return lidar_->stats(); }
  drivers::io::CanDriverStats can_stats() const { return can_->stats(); }

 private:
  std::array<core::StreamView, core::kInputStreams> views() noexcept;
  core::StreamWatermark& watermark(core::InputStream s) {
    return watermarks_[static_cast<std::size_t>(s)];
  }

  std::array<core::StreamWatermark, core::kInputStreams> watermarks_;
  drivers::io::LidarScanRing lidar_ring_;
  drivers::io::RadarScanRing radar_ring_;
  drivers::io::ImuSampleRing imu_ring_;
  std::unique_ptr<drivers::io::LidarDriverThread> lidar_;
  std::unique_ptr<drivers::io::CanDriverThread> can_;
  core::InputMerger merger_;
  bool lidar_ended_ = false;
  bool can_ended_ = false;
  bool holding_scan_ = false;  // the scan next() returned is still the ring's front
  core::RadarScan radar_;      // the one being handed to the callback
  std::function<void(const core::RadarScan&)> on_radar_;
  std::function<void(const core::ImuSample&)> on_imu_;
};

}  // namespace lrodom::daemon
