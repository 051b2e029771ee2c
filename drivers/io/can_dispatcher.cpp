#include "drivers/io/can_dispatcher.hpp"

#include "drivers/can/hex_text.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace lrodom::drivers::io {
namespace {

// The decoders see only this dispatcher's frames, so their own bus filters must agree with it.
std::optional<smartmicro::RadarCycleConfig> on_bus(std::optional<smartmicro::RadarCycleConfig> c,
                                                   std::uint8_t bus) {
  if (c) c->bus = bus;
  return c;
}
std::optional<xsens::ImuSampleAssemblerConfig> on_bus(
    std::optional<xsens::ImuSampleAssemblerConfig> c, std::uint8_t bus) {
  if (c) c->bus = bus;
  return c;
}

}  // namespace

std::vector<SocketCanFilter> kernel_filters(const CanBusConfig& config) {
  std::vector<SocketCanFilter> filters;
  if (config.radar) {
    // base .. base + 255 as aligned power-of-two blocks: one filter each (id, mask).
    std::uint32_t start = config.radar->base_id;
    const std::uint32_t end = std::min<std::uint32_t>(start + smartmicro::kMaxTargets + 1,
                                                      can::kStandardIdMask + 1);
    while (start < end) {
      std::uint32_t size = start == 0 ? can::kStandardIdMask + 1 : start & (~start + 1);
      while (start + size > end) size /= 2;
      filters.push_back({start, can::kStandardIdMask & ~(size - 1), false});
      start += size;
    }
  }
  if (config.imu) {
    const xsens::MtiCanIds& ids = config.imu->ids;
    const bool extended = config.imu->extended_ids;
    const std::uint32_t mask = extended ? can::kExtendedIdMask : can::kStandardIdMask;
    for (std::uint32_t id : {ids.error, ids.sample_time, ids.group_counter, ids.status_word,
                             ids.quaternion, ids.rate_of_turn, ids.acceleration}) {
      filters.push_back({id, mask, extended});
    }
  }
  return filters;
}

CanDispatcher::CanDispatcher(const CanBusConfig& config) : bus_(config.bus) {
  const auto radar = on_bus(config.radar, bus_);
  const auto imu = on_bus(config.imu, bus_);
  if (radar) radar_.emplace(*radar);
  if (imu) imu_.emplace(*imu);
  if (radar_ && imu_ && !imu->extended_ids) {
    const xsens::MtiCanIds& ids = imu->ids;
    for (std::uint32_t id : {ids.error, ids.sample_time, ids.group_counter, ids.status_word,
                             ids.quaternion, ids.rate_of_turn, ids.acceleration}) {
      if (radar_->claims(id)) {
        throw std::invalid_argument("bus " + std::to_string(bus_) + ": imu id " + can::hex_text(id, 3) +
                                    " lies in the radar's ids " + can::hex_text(radar->base_id, 3) + ".." +
                                    can::hex_text(radar->base_id + smartmicro::kMaxTargets, 3));
      }
    }
  }
}

DispatchOutcome CanDispatcher::dispatch(const can::CanFrame& frame) noexcept {
  if (frame.bus != bus_) {
    ++stats_.other_bus;
    return DispatchOutcome::kNothing;
  }
  ++stats_.frames;
  if (frame.error()) {
    if (const auto report = can::decode_error_frame(frame)) stats_.errors.count(*report);
    return DispatchOutcome::kNothing;
  }
  // The radar speaks 11-bit ids only; the IMU's width is configured.
  if (radar_ && !frame.extended() && radar_->claims(frame.id)) {
    ++stats_.radar_frames;
    const auto result = radar_->add_frame(frame);
    return result.outcome == smartmicro::FrameOutcome::kCycleComplete ? DispatchOutcome::kRadarScan
                                                                      : DispatchOutcome::kNothing;
  }
  if (imu_ && imu_->claims(frame.id)) {
    const auto result = imu_->add_frame(frame);
    if (result.outcome != xsens::FrameOutcome::kNotMine) {
      ++stats_.imu_frames;
      return result.outcome == xsens::FrameOutcome::kSampleComplete ? DispatchOutcome::kImuSample
                                                                    : DispatchOutcome::kNothing;
    }
  }
  count_unclaimed(frame);
  return DispatchOutcome::kNothing;
}

void CanDispatcher::count_unclaimed(const can::CanFrame& frame) noexcept {
  ++stats_.unclaimed_frames;
  UnclaimedIds& u = stats_.unclaimed;
  for (std::size_t i = 0; i < u.count; ++i) {
    if (u.entries[i].id == frame.id && u.entries[i].extended == frame.extended()) {
      ++u.entries[i].frames;
      return;
    }
  }
  if (u.count == UnclaimedIds::kTrackedIds) {
    ++u.untracked_frames;
    return;
  }
  u.entries[u.count++] = {frame.id, frame.extended(), 1};
}

}  // namespace lrodom::drivers::io
