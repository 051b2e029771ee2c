#include "drivers/velodyne/scan_assembler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "drivers/velodyne/azimuth.hpp"

namespace lrodom::drivers::velodyne {
namespace {

using core::TimeNs;

// A packet counts as lost when the next one arrives this many nominal periods late.
constexpr double kGapFactor = 1.5;
// Before the head speed is measured, a scan that starts more than this past the cut is partial.
constexpr int kDefaultPartialThresholdCdeg = 1000;
// A packet up to this many periods older than its predecessor is a reordering, not a clock step;
// and it takes this many older packets in a row to believe the clock stepped back.
constexpr TimeNs kReorderPeriods = 2;
constexpr std::uint32_t kClockStepConfirmation = 3;
constexpr std::uint32_t kUsPerHour = 3'600'000'000u;
// Point time offsets are 32-bit nanoseconds.
constexpr TimeNs kMaxScanDurationLimitNs = 4 * core::kNsPerSec;
// The slowest rotation the sensors support (300 rpm) bounds the points per revolution.
constexpr double kSlowestRevolutionUs = 200'000.0;

TimeNs floor_div(TimeNs a, TimeNs b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

}  // namespace

TimeNs join_top_of_hour(std::uint32_t us_past_hour, TimeNs reference) noexcept {
  const TimeNs hour_start = floor_div(reference, core::kNsPerHour) * core::kNsPerHour;
  TimeNs t = hour_start + static_cast<TimeNs>(us_past_hour) * core::kNsPerUs;
  if (t - reference > core::kNsPerHour / 2) {
    t -= core::kNsPerHour;
  } else if (reference - t > core::kNsPerHour / 2) {
    t += core::kNsPerHour;
  }
  return t;
}

std::size_t ScanAssembler::worst_case_points(core::LidarModel model) noexcept {
  const ModelSpec* spec = find_model_spec(model);
  if (spec == nullptr) {
    std::size_t most = 0;
    for (auto m : kSupportedModels) most = std::max(most, worst_case_points(m));
    return most;
  }
  // Dual return carries the most points per second: 384 returns every 6 block durations.
  const double packets = kSlowestRevolutionUs / packet_duration_us(*spec, core::ReturnMode::kDual);
  return (static_cast<std::size_t>(std::ceil(packets)) + 2) * kMaxReturnsPerPacket;
}

ScanAssembler::ScanAssembler(const ScanAssemblerConfig& config, ScanSink& sink)
    : config_(config),
      sink_(sink),
      cut_cdeg_(static_cast<int>(std::lround(config.cut_azimuth_deg * 100.0))),
      scratch_(config.scan_capacity != 0
                   ? config.scan_capacity
                   : worst_case_points(config.model.value_or(core::LidarModel::kUnknown))) {
  if (!(config.cut_azimuth_deg >= 0.0 && config.cut_azimuth_deg < 360.0)) {
    throw std::invalid_argument("cut_azimuth_deg: " + std::to_string(config.cut_azimuth_deg) +
                                " is not in [0, 360)");
  }
  if (config.max_scan_duration_ns <= 0 || config.max_scan_duration_ns > kMaxScanDurationLimitNs) {
    throw std::invalid_argument("max_scan_duration_ns: " +
                                std::to_string(config.max_scan_duration_ns) +
                                " is not in (0, 4 s]");
  }
  if (config.model && find_model_spec(*config.model) == nullptr) {
    throw std::invalid_argument("model: unknown is not a decodable model");
  }
  cut_cdeg_ = wrap_once(cut_cdeg_);
  if (config.host_clock) host_clock_.emplace(*config.host_clock);
}

PacketStatus ScanAssembler::add_packet(std::span<const std::uint8_t> payload,
                                       TimeNs receive_time) noexcept {
  const PacketStatus status = parse_data_packet(payload, packet_);
  switch (status) {
    case PacketStatus::kOk: break;
    case PacketStatus::kWrongLength: ++stats_.wrong_length; return status;
    case PacketStatus::kBadBlockFlag: ++stats_.bad_block_flag; return status;
    case PacketStatus::kBadAzimuth: ++stats_.bad_azimuth; return status;
    case PacketStatus::kUnknownProduct:
    case PacketStatus::kUnknownReturnMode: return status;  // not produced by the parser
  }
  if (const PacketStatus selected = select_model(packet_); selected != PacketStatus::kOk) {
    return selected;
  }
  const TimeNs t = packet_time(packet_, receive_time);
  if (last_packet_time_) {
    const TimeNs step = t - *last_packet_time_;
    if (step <= 0) {
      // A stray old packet is dropped; several in a row mean the sensor clock stepped back
      // (PPS lock gained, a reboot), and the timeline restarts.
      const bool stepped_back = step < -kReorderPeriods * period_ns() &&
                                ++packets_behind_ >= kClockStepConfirmation;
      if (!stepped_back) {
        ++stats_.out_of_order;
        return PacketStatus::kOk;
      }
      restart_timeline();
    } else if (step > config_.max_scan_duration_ns) {
      // Forward by more than a revolution may last: an outage or a clock step; either way no
      // revolution can span it.
      restart_timeline();
    }
  }
  packets_behind_ = 0;
  // Newer than the last packet but starting before its last firing: the packets overlap in
  // time, which no sensor does; the timestamps or the configured model are wrong.
  if (last_packet_time_ && t <= last_point_time_) {
    ++stats_.overlapping;
    return PacketStatus::kOk;
  }
  note_gap(t);
  last_packet_time_ = t;
  map_to_host(t, receive_time);
  last_packet_first_cdeg_ = packet_.blocks[0].azimuth_cdeg;
  ++stats_.data_packets;

  decode_returns(packet_, *spec_, mode_, decoded_);
  append_returns(t);
  stats_.invalid_returns += decoded_.invalid_returns;
  if (scan_ != nullptr) {
    scan_->counters.invalid_returns += decoded_.invalid_returns;
    // A packet with no echo at all still belongs to the revolution it was fired in.
    count_packet_in_scan();
    if (pending_gap_) attribute_gap();
  }
  pending_gap_ = false;
  return PacketStatus::kOk;
}

void ScanAssembler::flush() noexcept {
  if (scan_ == nullptr) return;
  // The capture ended before the head came round to the cut.
  scan_->partial = true;
  close_scan();
}

PacketStatus ScanAssembler::select_model(const DataPacket& packet) noexcept {
  const ModelSpec* spec = nullptr;
  if (config_.model) {
    spec = find_model_spec(*config_.model);
    if (packet.product_id != spec->product_id) ++stats_.product_mismatch;
  } else {
    spec = find_model_spec(model_from_product_id(packet.product_id));
    if (spec == nullptr) {
      ++stats_.unknown_product;
      return PacketStatus::kUnknownProduct;
    }
  }
  const core::ReturnMode mode = return_mode_from_byte(packet.return_mode);
  if (mode == core::ReturnMode::kUnknown) {
    ++stats_.unknown_return_mode;
    return PacketStatus::kUnknownReturnMode;
  }
  if (spec_ != nullptr && (spec != spec_ || mode != mode_)) {
    // One scan never mixes geometries or echo layouts.
    ++stats_.model_changes;
    if (scan_ != nullptr) {
      scan_->partial = true;
      close_scan();
    }
    rate_cdeg_per_ns_ = 0.0;
  }
  spec_ = spec;
  mode_ = mode;
  return PacketStatus::kOk;
}

TimeNs ScanAssembler::period_ns() const noexcept {
  return static_cast<TimeNs>(packet_duration_us(*spec_, mode_) * 1000.0);
}

TimeNs ScanAssembler::packet_time(const DataPacket& packet, TimeNs receive_time) noexcept {
  const bool sensor_time_usable =
      config_.time_source == PacketTimeSource::kSensorTopOfHour && packet.timestamp_us < kUsPerHour;
  if (sensor_time_usable) return join_top_of_hour(packet.timestamp_us, receive_time);
  if (config_.time_source == PacketTimeSource::kSensorTopOfHour) ++stats_.bad_timestamp;
  const TimeNs t = receive_time - period_ns();
  // Datagrams read in one batch without kernel timestamps share one read time; the sensor sent
  // them one period apart.
  if (last_packet_time_ && t <= *last_packet_time_) return *last_packet_time_ + period_ns();
  return t;
}

ClockMapperConfig free_running_lidar_clock() noexcept {
  ClockMapperConfig c;
  c.tick_ns = 1;
  c.counter_bits = 64;
  return c;
}

void ScanAssembler::map_to_host(TimeNs t, TimeNs receive_time) noexcept {
  if (!host_clock_) return;
  // The sensor sends a packet after its last firing: that instant, not the first, is the one
  // the receive time follows by the network's delay.
  const TimeNs last_firing = t + period_ns();
  const ClockMapping m = host_clock_->observe(static_cast<std::uint64_t>(last_firing), receive_time);
  host_offset_ns_ = m.host_ns - last_firing;
  stats_.host_clock = host_clock_->stats();
}

void ScanAssembler::restart_timeline() noexcept {
  ++stats_.time_jumps;
  if (scan_ != nullptr) {
    scan_->partial = true;
    close_scan();
  }
  last_packet_time_.reset();
  pending_gap_ = false;
}

void ScanAssembler::note_gap(TimeNs packet_start) noexcept {
  if (!last_packet_time_) return;
  const auto period = static_cast<double>(period_ns());
  const auto dt = static_cast<double>(packet_start - *last_packet_time_);
  if (dt > kGapFactor * period) {
    // dt is at most max_scan_duration_ns (4 s at most), so this fits easily.
    const auto missing = static_cast<std::uint32_t>(std::max(1.0, std::round(dt / period) - 1));
    ++stats_.gaps;
    stats_.missing_packets += missing;
    pending_gap_ = true;
    pending_missing_ = missing;
    return;
  }
  // Head speed from consecutive packets only: across a hole the azimuth may have wrapped.
  const int advance = wrap_once(packet_.blocks[0].azimuth_cdeg - last_packet_first_cdeg_);
  if (advance < kHalfTurnCdeg) {
    const double rate = advance / dt;
    rate_cdeg_per_ns_ = rate_cdeg_per_ns_ == 0.0 ? rate : 0.9 * rate_cdeg_per_ns_ + 0.1 * rate;
  }
}

int ScanAssembler::past_cut(std::uint16_t firing_cdeg) const noexcept {
  const int rel = firing_cdeg - cut_cdeg_;
  return rel < 0 ? rel + kCdegPerTurn : rel;
}

bool ScanAssembler::crosses_cut(int cur, TimeNs t) const noexcept {
  const int prev = last_past_cut_cdeg_;
  const int forward = cur >= prev ? cur - prev : cur - prev + kCdegPerTurn;
  const auto quiet = static_cast<double>(t - last_point_time_);
  if (rate_cdeg_per_ns_ > 0.0 && quiet > kGapFactor * static_cast<double>(period_ns())) {
    // After a hole (or packets without a single echo) the azimuth alone is ambiguous: the head
    // speed says how far it really went, whole turns included.
    const double travelled = rate_cdeg_per_ns_ * quiet;
    return cur < prev || std::round((travelled - forward) / kCdegPerTurn) >= 1.0;
  }
  // A small backward step (rounding, jitter between packets) is not a wrap.
  return cur < prev && forward < kHalfTurnCdeg;
}

void ScanAssembler::append_returns(TimeNs packet_start) noexcept {
  const std::size_t n = decoded_.count;
  std::size_t i = 0;
  while (i < n) {
    // The first return of a run decides which scan it opens or continues...
    const TimeNs t = packet_start + static_cast<TimeNs>(decoded_.returns[i].time_offset_ns);
    const int cur = past_cut(decoded_.returns[i].firing_azimuth_cdeg);
    if (scan_ == nullptr) {
      open_scan(cur, t);
    } else if (crosses_cut(cur, t)) {
      // A hole that spans the cut took this revolution's tail.
      if (pending_gap_) attribute_gap();
      close_scan();
      open_scan(cur, t);
    } else if (t - scan_->start_ns > config_.max_scan_duration_ns) {
      ++stats_.stalled_scans;
      close_scan();
      open_scan(cur, t);
    }
    if (pending_gap_) attribute_gap();
    count_packet_in_scan();
    // ...and the run extends, without any more decisions, to the next cut or the time limit.
    const TimeNs deadline = scan_->start_ns + config_.max_scan_duration_ns;
    int prev = cur;
    std::size_t end = i + 1;
    for (; end < n; ++end) {
      const DecodedReturn& r = decoded_.returns[end];
      const int next = past_cut(r.firing_azimuth_cdeg);
      if (next < prev && prev - next > kHalfTurnCdeg) break;
      if (packet_start + static_cast<TimeNs>(r.time_offset_ns) > deadline) break;
      prev = next;
    }
    copy_run(i, end, packet_start);
    last_past_cut_cdeg_ = prev;
    i = end;
  }
}

void ScanAssembler::copy_run(std::size_t begin, std::size_t end, TimeNs packet_start) noexcept {
  const DecodedReturn& last = decoded_.returns[end - 1];
  last_point_time_ = packet_start + static_cast<TimeNs>(last.time_offset_ns);
  scan_->end_ns = last_point_time_;
  // Offsets within the scan: the packet's offset from the scan start plus the return's own.
  const auto base = static_cast<std::uint32_t>(packet_start - scan_->start_ns);
  const std::span<core::LidarPoint> out = scan_->grow(end - begin);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const DecodedReturn& r = decoded_.returns[begin + k];
    core::LidarPoint& p = out[k];
    p.x = r.x;
    p.y = r.y;
    p.z = r.z;
    p.intensity = static_cast<float>(r.reflectivity);
    p.time_offset_ns = base + r.time_offset_ns;
    p.azimuth_cdeg = r.azimuth_cdeg;
    p.ring = r.ring;
    p.echo = r.echo;
  }
}

void ScanAssembler::count_packet_in_scan() noexcept {
  if (scan_packet_mark_ == stats_.data_packets) return;
  ++scan_->counters.packets;
  scan_packet_mark_ = stats_.data_packets;
}

void ScanAssembler::attribute_gap() noexcept {
  ++scan_->counters.gaps;
  scan_->counters.missing_packets += pending_missing_;
  pending_gap_ = false;
}

void ScanAssembler::open_scan(int first_past_cut_cdeg, TimeNs t) noexcept {
  scan_ = sink_.begin_scan();
  scan_from_sink_ = scan_ != nullptr;
  if (!scan_from_sink_) scan_ = &scratch_;
  scan_->clear();
  scan_packet_mark_ = 0;
  scan_->sequence = next_sequence_++;
  scan_offset_ns_ = host_offset_ns_;
  scan_->start_ns = t;
  scan_->end_ns = t;
  scan_->model = spec_->model;
  scan_->return_mode = mode_;
  // A revolution that starts well past the cut lost its beginning (start-up or a hole).
  const double packet_span =
      rate_cdeg_per_ns_ * packet_duration_us(*spec_, mode_) * 1000.0 * kGapFactor;
  const double threshold = rate_cdeg_per_ns_ > 0.0 ? packet_span : kDefaultPartialThresholdCdeg;
  scan_->partial = first_past_cut_cdeg > threshold;
}

void ScanAssembler::close_scan() noexcept {
  // Onto the host base (0 with the packet times used as is); the point offsets are relative.
  scan_->start_ns += scan_offset_ns_;
  scan_->end_ns += scan_offset_ns_;
  if (scan_->partial) ++stats_.partial_scans;
  stats_.overflow_points += scan_->counters.overflow_points;
  if (scan_from_sink_) {
    sink_.publish_scan();
    ++stats_.scans_published;
  } else {
    ++stats_.scans_dropped;
  }
  scan_ = nullptr;
}

}  // namespace lrodom::drivers::velodyne
