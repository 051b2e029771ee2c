#include "drivers/xsens/imu_sample_assembler.hpp"

#include "drivers/can/hex_text.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace lrodom::drivers::xsens {
namespace {

void require_range(double value, const char* key) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("xsens.") + key + ": " + std::to_string(value) +
                                " is not a positive finite limit");
  }
}

template <std::size_t N>
bool within(const std::array<double, N>& v, double limit) noexcept {
  for (double c : v) {
    if (std::fabs(c) > limit) return false;
  }
  return true;
}

}  // namespace

ImuSampleAssembler::ImuSampleAssembler(const ImuSampleAssemblerConfig& config)
    : config_(config),
      ids_{config.ids.error,       config.ids.sample_time, config.ids.group_counter,
           config.ids.status_word, config.ids.quaternion,  config.ids.rate_of_turn,
           config.ids.acceleration},
      clock_(config.clock) {
  static constexpr std::array<const char*, kFieldCount> kNames{
      "error",      "sample_time",  "group_counter", "status_word",
      "quaternion", "rate_of_turn", "acceleration"};
  const std::uint32_t mask = config.extended_ids ? can::kExtendedIdMask : can::kStandardIdMask;
  for (std::size_t i = 0; i < kFieldCount; ++i) {
    const std::string key = std::string("xsens.ids.") + kNames[i] + ": " + can::hex_text(ids_[i]);
    if (ids_[i] > mask) {
      throw std::invalid_argument(
          key + (config.extended_ids ? " is not a 29-bit CAN id" : " is not an 11-bit CAN id"));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (ids_[j] == ids_[i]) {
        throw std::invalid_argument(key + " is already the id of " + kNames[j]);
      }
    }
  }
  require_range(config.max_rate_of_turn_radps, "max_rate_of_turn_radps");
  require_range(config.max_acceleration_mps2, "max_acceleration_mps2");
  if (config.latency_ns < 0 || config.latency_ns > core::kNsPerSec) {
    throw std::invalid_argument("xsens.latency_ns: " + std::to_string(config.latency_ns) +
                                " is not in 0..1000000000");
  }
}

bool ImuSampleAssembler::claims(std::uint32_t id) const noexcept {
  for (std::uint32_t mine : ids_) {
    if (mine == id) return true;
  }
  return false;
}

std::optional<ImuSampleAssembler::Field> ImuSampleAssembler::field_of(
    const can::CanFrame& frame) const noexcept {
  if (frame.error() || frame.bus != config_.bus || frame.extended() != config_.extended_ids) {
    return std::nullopt;
  }
  for (std::size_t i = 0; i < kFieldCount; ++i) {
    if (ids_[i] == frame.id) return static_cast<Field>(i);
  }
  return std::nullopt;
}

FrameResult ImuSampleAssembler::add_frame(const can::CanFrame& frame) noexcept {
  const std::optional<Field> field = field_of(frame);
  if (!field) return {};
  ++stats_.frames;
  if (frame.remote() || frame.fd()) return drop(DropReason::kNotClassic, stats_.not_classic);
  // A DLC of 9..15 (raw_dlc set) is no MTi field's; a len past 8 can only come from a broken
  // source, and bytes() would then reach past the frame's data.
  if (frame.len > can::kMaxClassicData || frame.raw_dlc != 0) {
    return drop(DropReason::kWrongDlc, stats_.wrong_dlc);
  }
  return decode(*field, frame);
}

FrameResult ImuSampleAssembler::decode(Field field, const can::CanFrame& frame) noexcept {
  const std::span<const std::uint8_t> payload = frame.bytes();
  core::ImuSample& s = group_.sample;
  switch (field) {
    case Field::kError: {
      const auto code = decode_error(payload);
      if (!code) break;
      ++stats_.sensor_errors;
      last_error_ = *code;
      return {FrameOutcome::kConsumed};
    }
    case Field::kSampleTime: {
      const auto ticks = decode_sample_time(payload);
      if (!ticks) break;
      const FrameResult r = lead(field);
      s.sensor_time = *ticks;
      const ClockMapping mapping = clock_.observe(*ticks, frame.time_ns);
      stats_.clock = clock_.stats();
      group_.clock_restarted = mapping.status == ClockStatus::kRestarted;
      if (__builtin_sub_overflow(mapping.host_ns, config_.latency_ns, &s.time_ns)) {
        s.time_ns = mapping.host_ns;  // only within 1 s of the int64 limit: no real time
      }
      return r;
    }
    case Field::kGroupCounter: {
      const auto counter = decode_group_counter(payload);
      if (!counter) break;
      const FrameResult r = lead(field);
      s.sequence = *counter;
      if (!config_.sensor_sends_sample_time &&
          __builtin_sub_overflow(frame.time_ns, config_.latency_ns, &s.time_ns)) {
        s.time_ns = frame.time_ns;
      }
      return r;
    }
    case Field::kStatusWord: {
      const auto status = decode_status_word(payload);
      if (!status) break;
      const FrameResult r = join(field);
      if (r.outcome == FrameOutcome::kConsumed) s.status = *status;
      return r;
    }
    case Field::kQuaternion: {
      const auto q = decode_quaternion(payload);
      if (!q) break;
      const FrameResult r = join(field);
      if (r.outcome == FrameOutcome::kConsumed) {
        s.orientation_wxyz = *q;
        s.has_orientation = true;
      }
      return r;
    }
    case Field::kRateOfTurn: {
      const auto w = decode_rate_of_turn(payload);
      if (!w) break;
      if (!within(*w, config_.max_rate_of_turn_radps)) {
        return drop(DropReason::kOutOfRange, stats_.out_of_range);
      }
      const FrameResult r = join(field);
      if (r.outcome != FrameOutcome::kConsumed) return r;
      s.gyro_radps = *w;
      return complete_if_ready();
    }
    case Field::kAcceleration: {
      const auto a = decode_acceleration(payload);
      if (!a) break;
      if (!within(*a, config_.max_acceleration_mps2)) {
        return drop(DropReason::kOutOfRange, stats_.out_of_range);
      }
      const FrameResult r = join(field);
      if (r.outcome != FrameOutcome::kConsumed) return r;
      s.accel_mps2 = *a;
      return complete_if_ready();
    }
  }
  return drop(DropReason::kWrongDlc, stats_.wrong_dlc);
}

FrameResult ImuSampleAssembler::lead(Field leader) noexcept {
  constexpr std::uint8_t kLeaders = bit(Field::kSampleTime) | bit(Field::kGroupCounter);
  const bool joins = group_.open && (group_.fields & ~kLeaders) == 0 && !group_.has(leader);
  if (!joins) {
    close_group();
    group_ = Group{};
    group_.open = true;
  }
  group_.fields = static_cast<std::uint8_t>(group_.fields | bit(leader));
  return {FrameOutcome::kConsumed};
}

FrameResult ImuSampleAssembler::join(Field data) noexcept {
  if (!group_.open) return drop(DropReason::kNoGroup, stats_.no_group);
  if (group_.has(data)) {
    close_group();
    return drop(DropReason::kNoGroup, stats_.no_group);
  }
  if (group_.finished) return drop(DropReason::kAfterComplete, stats_.after_complete);
  group_.fields = static_cast<std::uint8_t>(group_.fields | bit(data));
  return {FrameOutcome::kConsumed};
}

FrameResult ImuSampleAssembler::complete_if_ready() noexcept {
  if (!group_.has(Field::kRateOfTurn) || !group_.has(Field::kAcceleration)) {
    return {FrameOutcome::kConsumed};
  }
  group_.finished = true;
  if (config_.sensor_sends_sample_time && !group_.has(Field::kSampleTime)) {
    return drop(DropReason::kNoSampleTime, stats_.no_sample_time);
  }
  const core::TimeNs t = group_.sample.time_ns;
  if (last_sample_ns_ && t <= *last_sample_ns_ && !group_.clock_restarted) {
    return drop(DropReason::kTimeNotIncreasing, stats_.time_not_increasing);
  }
  last_sample_ns_ = t;
  completed_ = group_.sample;
  ++stats_.samples;
  return {FrameOutcome::kSampleComplete};
}

void ImuSampleAssembler::close_group() noexcept {
  if (group_.open && !group_.finished) ++stats_.incomplete_dropped;
  group_.open = false;
}

}  // namespace lrodom::drivers::xsens
