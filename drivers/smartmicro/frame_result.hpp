#pragma once
// What RadarCycleAssembler::add_frame made of one CAN frame, and why a cycle was dropped. Each
// drop reason has its own counter in RadarCycleStats.

#include <cstdint>
#include <string_view>

namespace lrodom::drivers::smartmicro {

enum class FrameOutcome : std::uint8_t {
  kNotMine,        // not this radar's: another id, an extended id, another bus, an error frame
  kIgnored,        // this radar's id but nothing to assemble (remote, CAN FD, no cycle open)
  kConsumed,       // joined the cycle in progress
  kCycleComplete,  // completed the cycle: completed() holds it
  kCycleDropped,   // the cycle in progress was dropped; FrameResult::reason says why
};

enum class DropReason : std::uint8_t {
  kNone,
  kHeaderOutOfOrder,   // a header mux other than the one due, or a target frame before mux 2
  kTargetBeyondCount,  // a target id past base + announced count
  kTargetRepeated,     // a target frame that was already due before the one due now
  kTargetMissing,      // a target frame from after the one due: the due one was lost
  kNewHeaderBeforeCompletion,  // mux 0 of the next cycle (which then starts)
  kWrongDlc,                   // a classic data frame on our ids without exactly 8 data bytes
};

struct FrameResult {
  FrameOutcome outcome = FrameOutcome::kNotMine;
  DropReason reason = DropReason::kNone;  // set when outcome is kCycleDropped

  friend bool operator==(const FrameResult&, const FrameResult&) = default;
};

constexpr std::string_view to_string(DropReason r) {
  switch (r) {
    case DropReason::kNone:
      return "none";
    case DropReason::kHeaderOutOfOrder:
      return "header out of order";
    case DropReason::kTargetBeyondCount:
      return "target id beyond announced count";
    case DropReason::kTargetRepeated:
      return "target frame repeated";
    case DropReason::kTargetMissing:
      return "target frame missing";
    case DropReason::kNewHeaderBeforeCompletion:
      return "new header before completion";
    case DropReason::kWrongDlc:
      return "wrong dlc";
  }
  return "unknown";
}

}  // namespace lrodom::drivers::smartmicro
