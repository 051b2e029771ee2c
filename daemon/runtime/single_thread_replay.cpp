#include "daemon/runtime/single_thread_replay.hpp"

#include <optional>
#include <stdexcept>

#include "daemon/runtime/replay_sources.hpp"

namespace lrodom::daemon {
namespace {

// The rings need only hold what one step of a driver can bring beyond what the merger takes:
// a read of 64 datagrams (85 ms of a VLP-16) completes at most one revolution, and the CAN log
// is read only while the radar and IMU streams are behind, 60 ms of look-ahead plus a read of
// 64 frames. A full ring drops (counted in the drivers' stats): the tests check it never does.
constexpr std::size_t kLidarRing = 4;
constexpr std::size_t kRadarRing = 64;
constexpr std::size_t kImuRing = 1024;

}  // namespace

SingleThreadReplay::SingleThreadReplay(const std::string& pcap_path, const std::string& can_path,
                                       const DriverSettings& drivers)
    : lidar_ring_(kLidarRing, [&](std::size_t) { return scan_slot_for(drivers); }),
      radar_ring_(kRadarRing),
      imu_ring_(kImuRing),
      merger_(drivers.radar_lead_ns) {
  drivers::io::LidarDriverConfig lidar;
  lidar.assembler = drivers.lidar;
  std::string error;
  lidar_ = drivers::io::LidarDriverThread::create(
      lidar, pcap_replay_source(pcap_path, drivers, 0.0), lidar_ring_, error,
      &watermark(core::InputStream::kLidar));
  if (!lidar_) throw std::runtime_error(error);
  can_ = std::make_unique<drivers::io::CanDriverThread>(
      can_driver_config(drivers), candump_replay_source(can_path, drivers, 0.0), radar_ring_,
      imu_ring_,
      drivers::io::CanWatermarks{&watermark(core::InputStream::kRadar),
                                 &watermark(core::InputStream::kImu)});
}

const core::LidarScan* SingleThreadReplay::next() {
  using core::InputStream;
  if (holding_scan_) {
    lidar_ring_.release();
    holding_scan_ = false;
  }
  for (;;) {
    const std::array<core::StreamView, core::kInputStreams> v = views();
    if (const std::optional<InputStream> stream = merger_.next(v)) {
      switch (*stream) {
        case InputStream::kImu: {
          core::ImuSample sample;
          imu_ring_.try_pop(sample);
          if (on_imu_) on_imu_(sample);
          continue;
        }
        case InputStream::kRadar:
          radar_ring_.try_pop(radar_);
          if (on_radar_) on_radar_(radar_);
          continue;
        case InputStream::kLidar:
          holding_scan_ = true;
          return lidar_ring_.try_front();
      }
    }
    if (core::InputMerger::all_finished(v)) return nullptr;
    // Read on where the merger is held back: the CAN log while a scan waits for it, else the
    // capture that is behind.
    const bool scan_waiting = v[static_cast<std::size_t>(InputStream::kLidar)].head.has_value();
    if (!can_ended_ && (scan_waiting || lidar_ended_ ||
                        v[static_cast<std::size_t>(InputStream::kLidar)].watermark >
                            v[static_cast<std::size_t>(InputStream::kImu)].watermark)) {
      can_ended_ = !can_->step(0);
    } else if (!lidar_ended_) {
      lidar_ended_ = !lidar_->step(0);
    } else {
      throw std::logic_error("replay: both captures read and the merger still waits");
    }
  }
}

std::array<core::StreamView, core::kInputStreams> SingleThreadReplay::views() noexcept {
  // As the core thread sees the rings (daemon/runtime/core_thread.cpp): each watermark before
  // its ring's head.
  std::array<core::StreamView, core::kInputStreams> v;
  v[0].watermark = watermarks_[0].watermark();
  if (const core::ImuSample* s = imu_ring_.try_front()) v[0].head = s->time_ns;
  v[1].watermark = watermarks_[1].watermark();
  if (const core::RadarScan* r = radar_ring_.try_front()) v[1].head = r->time_ns;
  v[2].watermark = watermarks_[2].watermark();
  if (const core::LidarScan* l = lidar_ring_.try_front()) v[2].head = l->end_ns;
  return v;
}

}  // namespace lrodom::daemon
