#include "tools/bench/sensor_replay.hpp"

#include <optional>
#include <stdexcept>

namespace lrodom::bench {
namespace {

std::size_t scan_capacity(const ReplayConfig& c) {
  return drivers::velodyne::ScanAssembler::worst_case_points(
      c.drivers.lidar.model.value_or(core::LidarModel::kUnknown));
}

}  // namespace

SensorReplay::SensorReplay(const std::string& pcap_path, const std::string& can_path,
                           const ReplayConfig& config)
    : config_(config), sink_(scan_capacity(config)) {
  for (const drivers::io::CanBusConfig& bus : daemon::can_bus_configs(config_.drivers)) {
    dispatchers_.emplace_back(bus);
  }
  std::string error;
  const std::array<std::uint16_t, 1> ports = {config_.drivers.lidar_data_port};
  pcap_ = drivers::capture::PcapUdpReader::open(pcap_path, ports, error);
  if (!pcap_) throw std::runtime_error(error);
  can_ = drivers::capture::CandumpReader::open(can_path, daemon::candump_buses(config_.drivers),
                                               error);
  if (!can_) throw std::runtime_error(error);
  assembler_ = std::make_unique<drivers::velodyne::ScanAssembler>(config_.drivers.lidar, sink_);
}

const core::LidarScan* SensorReplay::next() {
  using core::InputStream;
  for (;;) {
    const std::array<core::StreamView, core::kInputStreams> v = views();
    if (const std::optional<InputStream> stream = merger_.next(v)) {
      switch (*stream) {
        case InputStream::kImu:
          release_imu();
          continue;
        case InputStream::kRadar:
          release_radar();
          continue;
        case InputStream::kLidar: {
          // It stays intact until the next call: the assembler fills the sink's other scan.
          const core::LidarScan* scan = sink_.ready();
          sink_.take();
          return scan;
        }
      }
    }
    if (core::InputMerger::all_finished(v)) return nullptr;
    // Read on where the merger is held back: the CAN log while a scan waits for it, else the
    // capture that is behind.
    if (sink_.ready() != nullptr || pcap_done_) {
      read_can();
    } else if (can_done_ || v[static_cast<std::size_t>(InputStream::kLidar)].watermark <=
                                v[static_cast<std::size_t>(InputStream::kImu)].watermark) {
      read_pcap();
    } else {
      read_can();
    }
  }
}

std::array<core::StreamView, core::kInputStreams> SensorReplay::views() const {
  std::array<core::StreamView, core::kInputStreams> v;
  for (std::size_t i = 0; i < core::kInputStreams; ++i) v[i].watermark = watermarks_[i].watermark();
  if (!imu_queue_.empty()) v[0].head = imu_queue_.front().time_ns;
  if (!radar_queue_.empty()) v[1].head = radar_queue_.front().time_ns;
  if (const core::LidarScan* scan = sink_.ready()) v[2].head = scan->end_ns;
  return v;
}

void SensorReplay::read_pcap() {
  core::StreamWatermark& lidar = watermarks_[static_cast<std::size_t>(core::InputStream::kLidar)];
  drivers::capture::CapturedDatagram d;
  const bool more = pcap_->next(d) == drivers::capture::ReadStatus::kDatagram;
  if (more) {
    assembler_->add_packet(d.payload, d.capture_time_ns);
  } else {
    pcap_done_ = true;
    assembler_->flush();
  }
  if (const core::LidarScan* scan = sink_.ready()) {
    if (lidar.admit(scan->end_ns)) {
      lidar.advance(scan->end_ns);
    } else {
      sink_.take();
    }
  }
  if (!more) {
    lidar.finish();
  } else if (const std::optional<core::TimeNs> t = assembler_->unpublished_end_bound()) {
    lidar.advance(*t - 1);
  }
}

void SensorReplay::read_can() {
  using core::InputStream;
  core::StreamWatermark& radar = watermarks_[static_cast<std::size_t>(InputStream::kRadar)];
  core::StreamWatermark& imu = watermarks_[static_cast<std::size_t>(InputStream::kImu)];
  drivers::can::CanFrame frame;
  if (can_->next(frame) != drivers::capture::CandumpReadStatus::kFrame) {
    can_done_ = true;
    radar.finish();
    imu.finish();
    return;
  }
  // The reader gives only the configured buses, numbered as the dispatchers are.
  drivers::io::CanDispatcher& dispatcher = dispatchers_[frame.bus];
  switch (dispatcher.dispatch(frame)) {
    case drivers::io::DispatchOutcome::kRadarScan:
      push(InputStream::kRadar, radar_queue_, dispatcher.radar_scan(),
           dispatcher.radar_scan().time_ns);
      break;
    case drivers::io::DispatchOutcome::kImuSample:
      push(InputStream::kImu, imu_queue_, dispatcher.imu_sample(),
           dispatcher.imu_sample().time_ns);
      break;
    case drivers::io::DispatchOutcome::kNothing:
      break;
  }
  radar.advance(frame.time_ns - config_.drivers.can_lookahead_ns);
  imu.advance(frame.time_ns - config_.drivers.can_lookahead_ns);
}

template <typename Item>
void SensorReplay::push(core::InputStream stream, std::deque<Item>& queue, const Item& item,
                        core::TimeNs key) {
  core::StreamWatermark& w = watermarks_[static_cast<std::size_t>(stream)];
  if (!w.admit(key)) return;
  queue.push_back(item);
  w.advance(key);
}

void SensorReplay::release_radar() {
  radar_.push_back(radar_queue_.front());
  radar_queue_.pop_front();
  if (on_radar_) on_radar_(radar_.back());
  if (radar_.size() > config_.radar_history) radar_.pop_front();
}

void SensorReplay::release_imu() {
  imu_.push_back(imu_queue_.front());
  imu_queue_.pop_front();
  if (on_imu_) on_imu_(imu_.back());
  while (!imu_.empty() && imu_.front().time_ns < imu_.back().time_ns - config_.imu_history_ns) {
    imu_.pop_front();
  }
}

}  // namespace lrodom::bench
