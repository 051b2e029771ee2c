#include "tools/bench/sensor_replay.hpp"

#include <stdexcept>

namespace lrodom::bench {
namespace {

drivers::io::CanBusConfig bus_config(const ReplayConfig& c) {
  drivers::io::CanBusConfig bus;
  bus.radar = c.radar;
  bus.imu = c.imu;
  return bus;
}

std::size_t scan_capacity(const ReplayConfig& c) {
  return drivers::velodyne::ScanAssembler::worst_case_points(
      c.lidar.model.value_or(core::LidarModel::kUnknown));
}

}  // namespace

SensorReplay::SensorReplay(const std::string& pcap_path, const std::string& can_path,
                           const ReplayConfig& config)
    : config_(config), sink_(scan_capacity(config)), dispatcher_(bus_config(config)) {
  std::string error;
  const std::array<std::uint16_t, 1> ports = {config_.lidar_port};
  pcap_ = drivers::capture::PcapUdpReader::open(pcap_path, ports, error);
  if (!pcap_) throw std::runtime_error(error);
  const std::array<drivers::capture::CandumpBus, 1> buses = {{{config_.can_interface, 0}}};
  can_ = drivers::capture::CandumpReader::open(can_path, buses, error);
  if (!can_) throw std::runtime_error(error);
  assembler_ = std::make_unique<drivers::velodyne::ScanAssembler>(config_.lidar, sink_);
}

const core::LidarScan* SensorReplay::next() {
  drivers::capture::CapturedDatagram d;
  const core::LidarScan* scan = nullptr;
  while (scan == nullptr && !pcap_done_) {
    if (pcap_->next(d) != drivers::capture::ReadStatus::kDatagram) {
      pcap_done_ = true;
      break;
    }
    assembler_->add_packet(d.payload, d.capture_time_ns);
    read_can_until(d.capture_time_ns);
    scan = sink_.take();
  }
  if (scan == nullptr && pcap_done_ && !flushed_) {
    flushed_ = true;
    assembler_->flush();
    scan = sink_.take();
  }
  if (scan != nullptr) read_can_until(scan->end_ns + config_.can_lookahead_ns);
  return scan;
}

void SensorReplay::read_can_until(core::TimeNs t) {
  while (!can_done_) {
    if (!has_pending_) {
      if (can_->next(pending_) != drivers::capture::CandumpReadStatus::kFrame) {
        can_done_ = true;
        return;
      }
      has_pending_ = true;
    }
    if (pending_.time_ns > t) return;
    has_pending_ = false;
    switch (dispatcher_.dispatch(pending_)) {
      case drivers::io::DispatchOutcome::kRadarScan:
        radar_.push_back(dispatcher_.radar_scan());
        if (on_radar_) on_radar_(radar_.back());
        if (radar_.size() > config_.radar_history) radar_.pop_front();
        break;
      case drivers::io::DispatchOutcome::kImuSample:
        imu_.push_back(dispatcher_.imu_sample());
        if (on_imu_) on_imu_(imu_.back());
        while (!imu_.empty() &&
               imu_.front().time_ns < imu_.back().time_ns - config_.imu_history_ns) {
          imu_.pop_front();
        }
        break;
      case drivers::io::DispatchOutcome::kNothing:
        break;
    }
  }
}

}  // namespace lrodom::bench
