#include "drivers/io/can_driver_thread.hpp"

#include <algorithm>

#include <chrono>
#include <ctime>
#include <stdexcept>

#include "drivers/io/socket_options.hpp"

namespace lrodom::drivers::io {

CanDriverThread::CanDriverThread(const CanDriverConfig& config,
                                 std::unique_ptr<CanFrameSource> source,
                                 RadarScanRing& radar_ring, ImuSampleRing& imu_ring,
                                 CanWatermarks watermarks)
    : config_(config),
      source_(std::move(source)),
      radar_ring_(radar_ring),
      imu_ring_(imu_ring),
      watermarks_(watermarks),
      batch_(std::make_unique<std::array<can::CanFrame, kMaxCanBatch>>()),
      worker_(config.thread_name) {
  if (config.buses.empty() || config.buses.size() > can::kMaxBuses) {
    throw std::invalid_argument("can: " + std::to_string(config.buses.size()) +
                                " buses configured (1.." + std::to_string(can::kMaxBuses) + ")");
  }
  dispatchers_.reserve(config.buses.size());
  for (const CanBusConfig& bus : config.buses) {
    if (dispatcher_of_bus_[bus.bus] != nullptr) {
      throw std::invalid_argument("can: bus " + std::to_string(bus.bus) + " configured twice");
    }
    dispatchers_.emplace_back(bus);
    dispatcher_of_bus_[bus.bus] = &dispatchers_.back();
    if (bus.radar && radar_bus_) {
      // The radar's watermark follows one radar's open cycle.
      throw std::invalid_argument("can: a radar on bus " + std::to_string(*radar_bus_) +
                                  " and another on bus " + std::to_string(bus.bus));
    }
    if (bus.radar) radar_bus_ = bus.bus;
    if (bus.imu) imu_bus_ = bus.bus;
  }
  local_stats_.bus_count = dispatchers_.size();
}

CanDriverThread::~CanDriverThread() { stop(); }

void CanDriverThread::start() {
  worker_.start([this] { run(); });
}

void CanDriverThread::stop() { worker_.stop(); }

CanDriverStats CanDriverThread::stats() const { return published_.read(); }

void CanDriverThread::run() noexcept {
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

bool CanDriverThread::step(int timeout_ms) noexcept {
  if (ended_) return false;
  if (read_once(timeout_ms)) return true;
  wind_up();
  ended_ = true;
  return false;
}

bool CanDriverThread::read_once(int timeout_ms) noexcept {
  const CanSourceRead r = source_->read(*batch_, timeout_ms);
  radar_bus_newest_.reset();
  imu_bus_newest_.reset();
  for (int i = 0; i < r.count; ++i) handle((*batch_)[static_cast<std::size_t>(i)]);
  if (config_.watermarks_follow_clock) follow_buses(r.drained);
  if (r.status != CanSourceStatus::kEnd) return true;
  local_stats_.finished = true;
  if (watermarks_.radar != nullptr) watermarks_.radar->finish();
  if (watermarks_.imu != nullptr) watermarks_.imu->finish();
  return false;
}

void CanDriverThread::wind_up() noexcept {
  collect_stats();
  local_stats_.stopped = true;
  published_.publish_final(local_stats_);
}

void CanDriverThread::handle(const can::CanFrame& frame) noexcept {
  ++local_stats_.frames;
  CanDispatcher* dispatcher = dispatcher_of_bus_[frame.bus];
  if (dispatcher == nullptr) {
    ++local_stats_.frames_unknown_bus;
    return;
  }
  switch (dispatcher->dispatch(frame)) {
    case DispatchOutcome::kRadarScan:
      count(push(radar_ring_, dispatcher->radar_scan(), watermarks_.radar),
            local_stats_.radar_scans, local_stats_.radar_scans_dropped,
            local_stats_.radar_scans_late);
      break;
    case DispatchOutcome::kImuSample:
      count(push(imu_ring_, dispatcher->imu_sample(), watermarks_.imu), local_stats_.imu_samples,
            local_stats_.imu_samples_dropped, local_stats_.imu_samples_late);
      break;
    case DispatchOutcome::kNothing:
      break;
  }
  if (!config_.watermarks_follow_clock) {
    advance_watermarks(frame);
    return;
  }
  if (frame.bus == radar_bus_) radar_bus_newest_ = frame.time_ns;
  if (frame.bus == imu_bus_) imu_bus_newest_ = frame.time_ns;
}

void CanDriverThread::follow_buses(std::uint8_t drained) noexcept {
  // Each stream from its own bus: one socket's frames come in time order, two sockets' do not
  // (a backlog read from one bus first would carry the other's watermark past its queued
  // frames). A bus with nothing more waiting is complete up to now.
  const core::TimeNs now = detail::clock_now(CLOCK_REALTIME);
  const auto follow = [&](core::StreamWatermark* w, std::optional<std::uint8_t> bus,
                          std::optional<core::TimeNs> newest, auto complete_up_to) {
    if (w == nullptr || !bus) return;
    const bool bus_drained = *bus < 8 && (drained & (1u << *bus)) != 0;
    if (bus_drained) {
      w->advance(complete_up_to(now));
    } else if (newest) {
      w->advance(complete_up_to(*newest));
    }
  };
  follow(watermarks_.radar, radar_bus_, radar_bus_newest_,
         [this](core::TimeNs t) { return radar_complete_up_to(t); });
  follow(watermarks_.imu, imu_bus_, imu_bus_newest_,
         [this](core::TimeNs t) { return t - config_.watermark_lookahead_ns; });
}

void CanDriverThread::advance_watermarks(const can::CanFrame& frame) noexcept {
  // A log is in one time order within each interface, and across interfaces to well within the
  // look-ahead (candump reads its sockets in turn): any frame completes both streams up to the
  // look-ahead; the radar's own bus's frames complete its stream as its open cycle allows.
  const core::TimeNs lookahead = frame.time_ns - config_.watermark_lookahead_ns;
  if (watermarks_.radar != nullptr) {
    watermarks_.radar->advance(radar_bus_ && frame.bus == *radar_bus_
                                   ? radar_complete_up_to(frame.time_ns)
                                   : lookahead);
  }
  if (watermarks_.imu != nullptr) watermarks_.imu->advance(lookahead);
}

core::TimeNs CanDriverThread::radar_complete_up_to(core::TimeNs bus_time) const noexcept {
  const core::TimeNs longest = bus_time - config_.watermark_lookahead_ns;
  const CanDispatcher* d = radar_bus_ ? dispatcher_of_bus_[*radar_bus_] : nullptr;
  const smartmicro::RadarCycleAssembler* radar = d != nullptr ? d->radar() : nullptr;
  if (radar == nullptr) return longest;
  const std::optional<core::TimeNs> open = radar->open_cycle_time();
  const core::TimeNs complete = open ? *open - 1 : bus_time - radar->config().latency_ns;
  return std::max(complete, longest);
}

template <typename Ring, typename Item>
CanDriverThread::Push CanDriverThread::push(Ring& ring, const Item& item,
                                            core::StreamWatermark* watermark) noexcept {
  if (watermark != nullptr && !watermark->admit(item.time_ns)) return Push::kLate;
  bool pushed = ring.try_push(item);
  if (!pushed && !config_.wait_when_full) return Push::kDropped;
  // Replay: the consumer sets the pace. Poll for room, but keep seeing a stop request.
  while (!pushed && !worker_.stop_requested()) {
    worker_.beat();
    std::this_thread::sleep_for(std::chrono::microseconds(200));
    pushed = ring.try_push(item);
  }
  if (!pushed) return Push::kStopped;
  if (watermark != nullptr) watermark->advance(item.time_ns);
  return Push::kPushed;
}

void CanDriverThread::count(Push outcome, std::uint64_t& pushed, std::uint64_t& dropped,
                            std::uint64_t& late) noexcept {
  if (outcome == Push::kPushed) ++pushed;
  if (outcome == Push::kDropped) ++dropped;
  if (outcome == Push::kLate) ++late;
  // kStopped: the thread is being stopped mid-replay; the item is neither delivered nor a loss.
}

void CanDriverThread::collect_stats() noexcept {
  for (std::size_t i = 0; i < dispatchers_.size(); ++i) {
    const CanDispatcher& d = dispatchers_[i];
    CanBusStats& s = local_stats_.buses[i];
    s.bus = d.bus();
    s.dispatch = d.stats();
    if (d.radar() != nullptr) s.radar = d.radar()->stats();
    if (d.imu() != nullptr) s.imu = d.imu()->stats();
  }
  source_->copy_counters(local_stats_.source);
}

}  // namespace lrodom::drivers::io
