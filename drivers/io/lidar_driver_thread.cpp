#include "drivers/io/lidar_driver_thread.hpp"

#include <chrono>
#include <ctime>
#include <string>
#include <thread>

#include "drivers/io/socket_options.hpp"
#include "drivers/velodyne/velodyne_packet.hpp"

namespace lrodom::drivers::io {
namespace {

// A replay waiting for room in the ring checks this often (a scan takes milliseconds to use).
constexpr std::chrono::microseconds kFullRingPoll{200};

}  // namespace

std::unique_ptr<LidarDriverThread> LidarDriverThread::open(const LidarDriverConfig& config,
                                                           LidarScanRing& ring, std::string& error,
                                                           core::StreamWatermark* watermark) {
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
  auto source = std::make_unique<UdpLidarSource>(std::move(*data.source), std::move(position));
  const std::uint16_t port = source->data_port();
  auto thread = create(config, std::move(source), ring, error, watermark);
  if (thread) thread->data_port_ = port;
  return thread;
}

std::unique_ptr<LidarDriverThread> LidarDriverThread::create(
    const LidarDriverConfig& config, std::unique_ptr<LidarDatagramSource> source,
    LidarScanRing& ring, std::string& error, core::StreamWatermark* watermark) {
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
  return std::unique_ptr<LidarDriverThread>(
      new LidarDriverThread(effective, std::move(source), ring, watermark));
}

LidarDriverThread::LidarDriverThread(const LidarDriverConfig& config,
                                     std::unique_ptr<LidarDatagramSource> source,
                                     LidarScanRing& ring, core::StreamWatermark* watermark)
    : config_(config),
      source_(std::move(source)),
      watermark_(watermark),
      sink_(*this, ring),
      assembler_(config.assembler, sink_),
      batch_(std::make_unique<std::array<ReceivedDatagram, kMaxBatch>>()),
      last_data_ns_(detail::clock_now(CLOCK_REALTIME)),
      worker_(config.thread_name) {}

LidarDriverThread::~LidarDriverThread() { stop(); }

void LidarDriverThread::start() {
  worker_.start([this] { run(); });
}

void LidarDriverThread::stop() { worker_.stop(); }

LidarDriverStats LidarDriverThread::stats() const { return published_.read(); }

core::LidarScan* LidarDriverThread::RingSink::begin_scan() noexcept {
  slot_ = ring_.try_claim();
  while (slot_ == nullptr && owner_.config_.wait_when_full && !owner_.worker_.stop_requested()) {
    owner_.worker_.beat();
    std::this_thread::sleep_for(kFullRingPoll);
    slot_ = ring_.try_claim();
  }
  return slot_;
}

void LidarDriverThread::RingSink::publish_scan() noexcept {
  core::StreamWatermark* w = owner_.watermark_;
  if (w != nullptr && !w->admit(slot_->end_ns)) {
    // Not committed: the slot is claimed again for the next scan.
    ++owner_.local_stats_.scans_late;
    return;
  }
  slot_->ready_host_ns = detail::clock_now(CLOCK_REALTIME);
  ring_.commit();
  if (w != nullptr) w->advance(slot_->end_ns);
}

void LidarDriverThread::run() noexcept {
  last_data_ns_ = detail::clock_now(CLOCK_REALTIME);
  while (!worker_.stop_requested()) {
    worker_.beat();
    if (!read_once(config_.poll_timeout_ms)) break;
    if (published_.due()) {
      collect_stats();
      published_.publish_now_and_then(local_stats_);
    }
  }
  wind_up();
}

bool LidarDriverThread::step(int timeout_ms) noexcept {
  if (ended_) return false;
  if (read_once(timeout_ms)) return true;
  wind_up();
  ended_ = true;
  return false;
}

bool LidarDriverThread::read_once(int timeout_ms) noexcept {
  const LidarSourceRead r = source_->read(*batch_, ports_, timeout_ms);
  bool data = false;
  for (int i = 0; i < r.count; ++i) {
    const ReceivedDatagram& d = (*batch_)[static_cast<std::size_t>(i)];
    if (ports_[static_cast<std::size_t>(i)] == LidarPort::kPosition) {
      handle_position(d);
      continue;
    }
    assembler_.add_packet(d.bytes(), d.receive_time_ns);
    advance_watermark();
    data = true;
  }
  if (data) {
    last_data_ns_ = detail::clock_now(CLOCK_REALTIME);
  } else {
    handle_silence();
  }
  if (r.status == LidarSourceStatus::kEnd) {
    local_stats_.finished = true;
    return false;
  }
  return true;
}

void LidarDriverThread::wind_up() noexcept {
  assembler_.flush();
  if (watermark_ != nullptr && local_stats_.finished) watermark_->finish();
  collect_stats();
  local_stats_.stopped = true;
  published_.publish_final(local_stats_);
}

void LidarDriverThread::handle_position(const ReceivedDatagram& d) noexcept {
  velodyne::PositionPacket p{};
  if (velodyne::parse_position_packet(d.bytes(), p) != velodyne::PacketStatus::kOk) {
    ++local_stats_.position_malformed;
    return;
  }
  ++local_stats_.position_packets;
  local_stats_.last_pps_status = p.pps_status_raw;
}

void LidarDriverThread::advance_watermark() noexcept {
  if (watermark_ == nullptr) return;
  // Every scan still to come ends at or after this bound (scan_assembler.hpp).
  if (const std::optional<core::TimeNs> t = assembler_.unpublished_end_bound()) {
    watermark_->advance(*t - 1);
  }
}

void LidarDriverThread::handle_silence() noexcept {
  if (config_.silence_ns <= 0) return;
  const core::TimeNs now = detail::clock_now(CLOCK_REALTIME);
  if (now - last_data_ns_ < config_.silence_ns) return;
  if (assembler_.has_open_scan()) {
    // The head stopped or the sensor went away mid-revolution: hand on what there is.
    ++local_stats_.silences;
    assembler_.flush();
  }
  // No packet for silence_ns: the next one, and every scan it starts, comes after now minus
  // the network's delay, far less than silence_ns.
  if (watermark_ != nullptr) watermark_->advance(now - config_.silence_ns);
}

void LidarDriverThread::collect_stats() noexcept {
  source_->copy_counters(local_stats_.source);
  local_stats_.assembler = assembler_.stats();
}

}  // namespace lrodom::drivers::io
