#pragma once
// Shared by the cycle assembler tests: result printing for GoogleTest and a frame feeder.

#include <gtest/gtest.h>

#include <ostream>
#include <vector>

#include "drivers/smartmicro/radar_cycle_assembler.hpp"
#include "test/drivers/smartmicro/target_list_encoder.hpp"

namespace lrodom::drivers::smartmicro {

// Found by GoogleTest through argument-dependent lookup, so failures name the outcome.
inline void PrintTo(const FrameResult& r, std::ostream* os) {
  constexpr const char* kOutcomes[] = {"kNotMine", "kIgnored", "kConsumed", "kCycleComplete",
                                       "kCycleDropped"};
  *os << kOutcomes[static_cast<int>(r.outcome)];
  if (r.outcome == FrameOutcome::kCycleDropped) *os << "(" << to_string(r.reason) << ")";
}

}  // namespace lrodom::drivers::smartmicro

namespace lrodom::test::smartmicro {

using drivers::can::CanFrame;
using drivers::smartmicro::DropReason;
using drivers::smartmicro::FrameOutcome;
using drivers::smartmicro::FrameResult;
using drivers::smartmicro::RadarCycleAssembler;
using drivers::smartmicro::RadarCycleConfig;

inline constexpr std::uint32_t kBase = 0x400;
inline constexpr core::TimeNs kStart = 1'700'000'000LL * core::kNsPerSec;

inline constexpr FrameResult kConsumed{FrameOutcome::kConsumed};
inline constexpr FrameResult kComplete{FrameOutcome::kCycleComplete};
inline constexpr FrameResult kIgnored{FrameOutcome::kIgnored};
inline constexpr FrameResult kNotMine{FrameOutcome::kNotMine};
inline constexpr FrameResult dropped(DropReason r) { return {FrameOutcome::kCycleDropped, r}; }

// Distinct, easily recognised targets: target i at (i + 1) m, speed -0.1 i m/s.
inline std::vector<Target> numbered_targets(std::size_t n) {
  std::vector<Target> targets(n);
  for (std::size_t i = 0; i < n; ++i) {
    targets[i].range_m = static_cast<double>(i + 1);
    targets[i].radial_speed_mps = -0.1 * static_cast<double>(i);
  }
  return targets;
}

// Feeds frames in order and returns the result of each.
inline std::vector<FrameResult> feed(RadarCycleAssembler& assembler,
                                     const std::vector<CanFrame>& frames) {
  std::vector<FrameResult> results;
  for (const CanFrame& f : frames) results.push_back(assembler.add_frame(f));
  return results;
}

// The frames of one cycle of numbered targets, the first received at `start`.
inline std::vector<CanFrame> cycle(std::size_t targets, core::TimeNs start = kStart) {
  return cycle_frames(kBase, CycleInfo{}, numbered_targets(targets), start);
}

}  // namespace lrodom::test::smartmicro
