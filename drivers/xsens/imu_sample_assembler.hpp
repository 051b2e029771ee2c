#pragma once
// Joins the CAN frames of an Xsens MTi's output groups into one ImuSample each.
//
// What the MTi sends: once per output period, every configured field as one group of classic
// frames back to back, in the order of its output configuration. That order, and CAN
// arbitration too when the frames queue together (the lower id wins), puts the default ids
// first to last: sample time 0x005, group counter 0x006, status word 0x011, quaternion 0x021,
// rate of turn 0x032, acceleration 0x034. The assembler depends on one part of it only: a
// group's sample time and/or group counter (its "leaders") come before its data.
//
// - A leader starts a new group, unless the open group holds nothing but the other leader (then
//   it joins: counter-then-time works as time-then-counter does). Starting a group closes the
//   previous one; one that never completed is dropped and counted (incomplete_dropped), and the
//   new one is unaffected.
// - A data frame joins the open group. A field the group already holds means the next group's
//   leaders were lost: the group closes and data frames are dropped (kNoGroup) until the next
//   leader. Frames before the first leader (joined mid-group) are dropped the same way.
// - The sample completes with the second of rate of turn and acceleration to arrive, provided
//   the group holds its sample time; without one it is dropped (kNoSampleTime), as its time
//   cannot be mapped. Status word and quaternion attach when they come before that, as they do
//   in the default order; after it they are dropped (kAfterComplete). Completing on the second
//   half rather than at the next group's leader saves one output period of latency.
// - A wrong DLC or an out-of-range rate of turn or acceleration drops that frame (counted); the
//   sample then lacks a half and is dropped as incomplete when its group closes.
// - Error frames are counted and their code kept; they belong to no group.
//
// Time: the sample time goes through a ClockMapper with the receive time of its own frame, the
// group's first and so the least held up by the group's other frames. A sample whose mapped time
// is not after the previous sample's (receive times out of order, as in a merged log) is
// dropped, so that the output stays in time order; after a clock restart any time is accepted,
// the restart being counted.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "core/common/imu_sample.hpp"
#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"
#include "drivers/clock/clock_mapper.hpp"
#include "drivers/xsens/frame_result.hpp"
#include "drivers/xsens/mti_can_fields.hpp"

namespace lrodom::drivers::xsens {

// The MTi's CAN ids, each configurable on the sensor; these are its defaults.
struct MtiCanIds {
  std::uint32_t error = 0x001;
  std::uint32_t sample_time = 0x005;
  std::uint32_t group_counter = 0x006;
  std::uint32_t status_word = 0x011;
  std::uint32_t quaternion = 0x021;
  std::uint32_t rate_of_turn = 0x032;
  std::uint32_t acceleration = 0x034;
};

// The mapper's defaults on the MTi's sample time counter.
constexpr ClockMapperConfig mti_clock_config() noexcept {
  ClockMapperConfig c;
  c.tick_ns = kSampleTimeTickNs;
  c.counter_bits = kSampleTimeBits;
  return c;
}

struct ImuSampleAssemblerConfig {
  MtiCanIds ids;
  bool extended_ids = false;  // the ids are 29-bit
  std::uint8_t bus = 0;       // only frames from this CanFrame::bus
  // Per axis; beyond the sensor's specified range a value is saturated or garbage. The defaults
  // are the MTi 600-series ranges (2000 deg/s, 10 g) with a little margin.
  double max_rate_of_turn_radps = 35.0;
  double max_acceleration_mps2 = 100.0;
  // Subtracted from the mapped time: from the sample instant to the sample time frame's earliest
  // arrival (filter delay, transmit time). 0..1 s; 0 until calibrated.
  core::TimeNs latency_ns = 0;
  ClockMapperConfig clock = mti_clock_config();
  // Whether the MTi is configured to send SampleTimeFine. Without it groups are keyed by their
  // group counter alone and stamped with the counter frame's receive time minus latency_ns:
  // no clock mapping, so the bus's delay jitter lands on the samples.
  bool sensor_sends_sample_time = true;
};

struct ImuAssemblerStats {
  std::uint64_t frames = 0;   // frames on our ids, bus and id width
  std::uint64_t samples = 0;  // completed
  // Frames dropped, by reason.
  std::uint64_t wrong_dlc = 0;
  std::uint64_t not_classic = 0;
  std::uint64_t out_of_range = 0;
  std::uint64_t no_group = 0;
  std::uint64_t after_complete = 0;
  // Groups that ended without a sample: groups = samples + these three.
  std::uint64_t incomplete_dropped = 0;  // a half missing (lost, wrong DLC or out of range)
  std::uint64_t no_sample_time = 0;
  std::uint64_t time_not_increasing = 0;
  std::uint64_t sensor_errors = 0;  // error frames from the sensor
  ClockMapperStats clock;           // delayed frames and restarts of the time mapping
};

class ImuSampleAssembler {
 public:
  // Throws std::invalid_argument for a bad configuration (start-up only).
  explicit ImuSampleAssembler(const ImuSampleAssemblerConfig& config);

  FrameResult add_frame(const can::CanFrame& frame) noexcept;

  // The last completed sample; valid after add_frame returned kSampleComplete, until the next
  // time it does.
  const core::ImuSample& completed() const noexcept { return completed_; }
  // Whether `id` is one of the configured ids (for the CAN dispatcher's table).
  bool claims(std::uint32_t id) const noexcept;

  const ImuAssemblerStats& stats() const noexcept { return stats_; }
  const ClockMapper& clock() const noexcept { return clock_; }
  // The code of the last error frame, if any came.
  std::optional<std::uint8_t> last_error() const noexcept { return last_error_; }

 private:
  // Indexes ids_ and the bits of Group::fields.
  enum class Field : std::uint8_t {
    kError,
    kSampleTime,
    kGroupCounter,
    kStatusWord,
    kQuaternion,
    kRateOfTurn,
    kAcceleration,
  };
  static constexpr std::size_t kFieldCount = 7;

  struct Group {
    bool open = false;
    bool finished = false;         // completed or dropped whole; only late frames can follow
    bool clock_restarted = false;  // its sample time restarted the clock mapper
    std::uint8_t fields = 0;       // bit per Field received
    core::ImuSample sample;
    bool has(Field f) const noexcept { return (fields & bit(f)) != 0; }
  };

  static constexpr std::uint8_t bit(Field f) noexcept {
    return static_cast<std::uint8_t>(1u << static_cast<unsigned>(f));
  }

  std::optional<Field> field_of(const can::CanFrame& frame) const noexcept;
  FrameResult decode(Field field, const can::CanFrame& frame) noexcept;
  FrameResult lead(Field leader) noexcept;
  FrameResult join(Field data) noexcept;
  FrameResult complete_if_ready() noexcept;
  void close_group() noexcept;
  FrameResult drop(DropReason reason, std::uint64_t& counter) noexcept {
    ++counter;
    return dropped(reason);
  }

  ImuSampleAssemblerConfig config_;
  std::array<std::uint32_t, kFieldCount> ids_;
  ClockMapper clock_;
  Group group_;
  core::ImuSample completed_;
  std::optional<core::TimeNs> last_sample_ns_;
  std::optional<std::uint8_t> last_error_;
  ImuAssemblerStats stats_;
};

}  // namespace lrodom::drivers::xsens
