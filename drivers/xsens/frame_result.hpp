#pragma once
// What ImuSampleAssembler::add_frame made of one CAN frame. A dropped frame is counted under its
// reason in ImuAssemblerStats.

#include <cstdint>
#include <string_view>

namespace lrodom::drivers::xsens {

enum class FrameOutcome : std::uint8_t {
  kNotMine,         // another id, bus or id width, or an error frame
  kConsumed,        // joined the sample in progress (or was an error report, counted)
  kSampleComplete,  // completed a sample: completed() holds it
  kDropped,         // ours but not used; FrameResult::reason says why
};

enum class DropReason : std::uint8_t {
  kNone,
  kWrongDlc,           // not the field's data length
  kNotClassic,         // a remote request or a CAN FD frame on our ids
  kOutOfRange,         // rate of turn or acceleration past the configured range
  kNoGroup,            // a data frame outside any group: its leaders lost, or before the first
  kAfterComplete,      // a quaternion or status word after its sample was complete
  kNoSampleTime,       // both halves of a sample, but its sample time was lost
  kTimeNotIncreasing,  // the sample mapped to no later a time than the previous one
};

struct FrameResult {
  FrameOutcome outcome = FrameOutcome::kNotMine;
  DropReason reason = DropReason::kNone;  // set when outcome is kDropped

  friend bool operator==(const FrameResult&, const FrameResult&) = default;
};

constexpr FrameResult dropped(DropReason reason) { return {FrameOutcome::kDropped, reason}; }

constexpr std::string_view to_string(DropReason r) {
  switch (r) {
    case DropReason::kNone:
      return "none";
    case DropReason::kWrongDlc:
      return "wrong dlc";
    case DropReason::kNotClassic:
      return "remote or fd frame";
    case DropReason::kOutOfRange:
      return "out of range";
    case DropReason::kNoGroup:
      return "no group";
    case DropReason::kAfterComplete:
      return "after complete";
    case DropReason::kNoSampleTime:
      return "no sample time";
    case DropReason::kTimeNotIncreasing:
      return "time not increasing";
  }
  return "unknown";
}

}  // namespace lrodom::drivers::xsens
