#include "drivers/io/lidar_driver_thread.hpp"

#include <poll.h>
#include <pthread.h>

#include <cerrno>
#include <chrono>
#include <string>
#include <thread>

#include "drivers/velodyne/velodyne_packet.hpp"

namespace lrodom::drivers::io {
namespace {

// 8 x 64 datagrams: about 0.7 s of VLP-16 data per loop at most.
constexpr int kMaxBatchesPerLoop = 8;

}  // namespace

std::unique_ptr<LidarDriverThread> LidarDriverThread::open(const LidarDriverConfig& config,
                                                           LidarScanRing& ring,
                                                           std::string& error) {
  // The producer owns the ring until start(), so it may look at a slot: scans are assembled in
  // the slots themselves and cannot hold more than a slot does.
  const core::LidarScan* slot = ring.try_claim();
  if (slot == nullptr) {
    error = "lidar: the scan ring has no free slot";
    return nullptr;
  }
  LidarDriverConfig effective = config;
  if (effective.assembler.scan_capacity == 0) {
    effective.assembler.scan_capacity = slot->capacity();
  } else if (effective.assembler.scan_capacity > slot->capacity()) {
    error = "lidar: scan capacity " + std::to_string(effective.assembler.scan_capacity) +
            " exceeds the ring's slots (" + std::to_string(slot->capacity()) + " points)";
    return nullptr;
  }
  UdpOpenResult data = UdpSocketSource::open(config.data);
  if (!data.source) {
    error = data.error;
    return nullptr;
  }
  std::optional<UdpSocketSource> position;
  if (config.position) {
    UdpOpenResult opened = UdpSocketSource::open(*config.position);
    if (!opened.source) {
      error = opened.error;
      return nullptr;
    }
    position = std::move(opened.source);
  }
  return std::unique_ptr<LidarDriverThread>(
      new LidarDriverThread(effective, ring, std::move(*data.source), std::move(position)));
}

LidarDriverThread::LidarDriverThread(const LidarDriverConfig& config, LidarScanRing& ring,
                                     UdpSocketSource data, std::optional<UdpSocketSource> position)
    : config_(config),
      sink_(ring),
      data_(std::move(data)),
      position_(std::move(position)),
      assembler_(config.assembler, sink_),
      batch_(std::make_unique<std::array<ReceivedDatagram, kMaxBatch>>()) {}

LidarDriverThread::~LidarDriverThread() { stop(); }

void LidarDriverThread::start() {
  if (thread_.joinable()) return;
  stop_requested_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this] { run(); });
  // Names show in top, ps -L and gdb; Linux allows 15 characters.
  pthread_setname_np(thread_.native_handle(), config_.thread_name.substr(0, 15).c_str());
}

void LidarDriverThread::stop() {
  if (!thread_.joinable()) return;
  stop_requested_.store(true, std::memory_order_relaxed);
  thread_.join();
}

LidarDriverStats LidarDriverThread::stats() const { return published_.read(); }

void LidarDriverThread::run() noexcept {
  std::array<pollfd, 2> fds{};
  fds[0] = {data_.fd(), POLLIN, 0};
  const nfds_t count = position_ ? 2 : 1;
  if (position_) fds[1] = {position_->fd(), POLLIN, 0};
  while (!stop_requested_.load(std::memory_order_relaxed)) {
    ++local_stats_.loop_iterations;
    const int ready = ::poll(fds.data(), count, config_.poll_timeout_ms);
    bool ok = ready >= 0 || errno == EINTR;
    if (ready > 0) {
      if (fds[0].revents != 0) ok = drain_data() && ok;
      if (count == 2 && fds[1].revents != 0) ok = drain_position() && ok;
    }
    if (!ok) {
      // A failing poll or socket returns at once, every time: without a wait the loop would
      // spin a core. One poll timeout keeps the stop flag seen as promptly as ever.
      ++local_stats_.wait_errors;
      std::this_thread::sleep_for(std::chrono::milliseconds(config_.poll_timeout_ms));
    }
    if (published_.due()) {
      collect_stats();
      published_.publish_now_and_then(local_stats_);
    }
  }
  assembler_.flush();
  collect_stats();
  local_stats_.stopped = true;
  published_.publish_final(local_stats_);
}

bool LidarDriverThread::drain_data() noexcept {
  // Take what is queued, a batch at a time, but at most kMaxBatchesPerLoop: under a flood the
  // loop must still come round to the stop flag, the position socket and the stats.
  for (int batch = 0; batch < kMaxBatchesPerLoop; ++batch) {
    const ReceiveResult r = data_.receive_batch(*batch_, 0);
    if (r.status == ReceiveStatus::kError) return false;
    if (r.status != ReceiveStatus::kOk || r.count == 0) return true;
    for (int i = 0; i < r.count; ++i) {
      const ReceivedDatagram& d = (*batch_)[static_cast<std::size_t>(i)];
      assembler_.add_packet(d.bytes(), d.receive_time_ns);
    }
    if (r.count < static_cast<int>(kMaxBatch)) return true;
  }
  return true;
}

bool LidarDriverThread::drain_position() noexcept {
  const ReceiveResult r = position_->receive_batch(*batch_, 0);
  if (r.status == ReceiveStatus::kError) return false;
  if (r.status != ReceiveStatus::kOk) return true;
  for (int i = 0; i < r.count; ++i) {
    velodyne::PositionPacket p{};
    if (velodyne::parse_position_packet((*batch_)[static_cast<std::size_t>(i)].bytes(), p) !=
        velodyne::PacketStatus::kOk) {
      ++local_stats_.position_malformed;
      continue;
    }
    ++local_stats_.position_packets;
    local_stats_.last_pps_status = p.pps_status_raw;
  }
  return true;
}

void LidarDriverThread::collect_stats() noexcept {
  local_stats_.data_socket = data_.counters();
  if (position_) local_stats_.position_socket = position_->counters();
  local_stats_.assembler = assembler_.stats();
}

}  // namespace lrodom::drivers::io
