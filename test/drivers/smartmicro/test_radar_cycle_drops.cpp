// Every way a cycle is dropped, that each is counted under its own reason, and that the next
// valid cycle still comes through. Frame positions in cycle(n): 0..2 = mux 0..2, then target i's
// part A at 3 + 2i and part B at 4 + 2i.

#include <gtest/gtest.h>

#include <vector>

#include "test/drivers/smartmicro/assembler_test_support.hpp"

namespace lrodom::test::smartmicro {
namespace {

using drivers::smartmicro::CycleDropCounts;

constexpr std::size_t part_a(std::size_t target) { return 3 + 2 * target; }
constexpr std::size_t part_b(std::size_t target) { return 4 + 2 * target; }

// Feeds `frames`, expects the frame at `at` to drop the cycle for `reason`, then expects a valid
// cycle after it to complete.
void expect_drop(std::vector<CanFrame> frames, std::size_t at, DropReason reason) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  const std::vector<FrameResult> results = feed(assembler, frames);
  for (std::size_t i = 0; i < at; ++i) ASSERT_EQ(results[i], kConsumed) << "frame " << i;
  ASSERT_EQ(results[at], dropped(reason)) << "frame " << at;
  EXPECT_EQ(assembler.stats().dropped.total(), 1U);
  EXPECT_EQ(assembler.stats().cycles_complete, 0U);
  EXPECT_EQ(feed(assembler, cycle(3, kStart + core::kNsPerSec)).back(), kComplete);
  EXPECT_EQ(assembler.completed().count, 3);
  EXPECT_EQ(assembler.completed().time_ns, kStart + core::kNsPerSec);
}

std::vector<CanFrame> with(std::vector<CanFrame> frames, std::size_t at, const CanFrame& f) {
  frames.insert(frames.begin() + static_cast<std::ptrdiff_t>(at), f);
  return frames;
}

std::vector<CanFrame> without(std::vector<CanFrame> frames, std::size_t at) {
  frames.erase(frames.begin() + static_cast<std::ptrdiff_t>(at));
  return frames;
}

CanFrame header(std::uint8_t mux) { return classic_frame(kBase, header_mux(mux), kStart); }

TEST(SmartmicroDrops, HeaderOutOfOrder) {
  // Mux 2 straight after mux 0.
  expect_drop(without(cycle(2), 1), 1, DropReason::kHeaderOutOfOrder);
  // Mux 1 twice.
  expect_drop(with(cycle(2), 2, header(1)), 2, DropReason::kHeaderOutOfOrder);
  // A target before mux 2.
  expect_drop(without(cycle(2), 2), 2, DropReason::kHeaderOutOfOrder);
  // The undefined mux 3.
  expect_drop(with(cycle(2), 1, header(3)), 1, DropReason::kHeaderOutOfOrder);
  // A header frame among the targets.
  expect_drop(with(cycle(2), part_b(0), header(2)), part_b(0), DropReason::kHeaderOutOfOrder);
}

TEST(SmartmicroDrops, TargetBeyondAnnouncedCount) {
  // Two targets announced, and a third target's frame instead of the cycle's end.
  auto frames = cycle(2);
  frames.push_back(classic_frame(kBase + 3, target_part_a({}), kStart));
  frames.erase(frames.begin() + part_a(1), frames.begin() + part_b(1) + 1);
  expect_drop(frames, part_a(1), DropReason::kTargetBeyondCount);
  // The highest id of all, with two targets announced.
  auto last = cycle(2);
  last[part_a(0)].id = kBase + 255;
  expect_drop(last, part_a(0), DropReason::kTargetBeyondCount);
}

TEST(SmartmicroDrops, TargetRepeated) {
  auto frames = cycle(3);
  expect_drop(with(frames, part_b(0), frames[part_a(0)]), part_b(0),
              DropReason::kTargetRepeated);  // part A twice
  expect_drop(with(frames, part_a(1), frames[part_b(0)]), part_a(1),
              DropReason::kTargetRepeated);  // part B twice
  expect_drop(with(frames, part_a(2), frames[part_a(0)]), part_a(2),
              DropReason::kTargetRepeated);  // an earlier target again
}

TEST(SmartmicroDrops, TargetMissing) {
  auto frames = cycle(3);
  // B before A: strict order, so part A counts as lost.
  std::swap(frames[part_a(0)], frames[part_b(0)]);
  expect_drop(frames, part_a(0), DropReason::kTargetMissing);
  expect_drop(without(cycle(3), part_b(0)), part_b(0), DropReason::kTargetMissing);  // B lost
  expect_drop(without(cycle(3), part_a(1)), part_a(1), DropReason::kTargetMissing);  // A lost
  // A whole target lost.
  auto skipped = cycle(3);
  skipped.erase(skipped.begin() + part_a(1), skipped.begin() + part_b(1) + 1);
  expect_drop(skipped, part_a(1), DropReason::kTargetMissing);
}

// The header that interrupts a cycle opens the next one, which must complete.
TEST(SmartmicroDrops, NewHeaderBeforeCompletionStartsTheNextCycle) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  auto first = cycle(3, kStart);
  first.resize(part_b(1));  // target 1's part B and target 2 never come
  feed(assembler, first);
  const auto second = cycle(2, kStart + 60 * core::kNsPerMs);
  const std::vector<FrameResult> results = feed(assembler, second);
  EXPECT_EQ(results[0], dropped(DropReason::kNewHeaderBeforeCompletion));
  for (std::size_t i = 1; i + 1 < results.size(); ++i) EXPECT_EQ(results[i], kConsumed) << i;
  EXPECT_EQ(results.back(), kComplete);
  EXPECT_EQ(assembler.completed().count, 2);
  EXPECT_EQ(assembler.completed().time_ns, kStart + 60 * core::kNsPerMs);
  EXPECT_EQ(assembler.stats().dropped.new_header_before_completion, 1U);
}

TEST(SmartmicroDrops, NewHeaderWhileTheHeaderIsIncomplete) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  const auto frames = cycle(1);
  EXPECT_EQ(assembler.add_frame(frames[0]), kConsumed);
  const std::vector<FrameResult> results = feed(assembler, frames);
  EXPECT_EQ(results[0], dropped(DropReason::kNewHeaderBeforeCompletion));
  EXPECT_EQ(results.back(), kComplete);
}

TEST(SmartmicroDrops, WrongDlcDropsAnOpenCycle) {
  auto short_frame = cycle(2);
  short_frame[part_a(1)].len = 7;
  expect_drop(short_frame, part_a(1), DropReason::kWrongDlc);
  // DLC 9..15 carries 8 bytes on the wire, but this sensor never sends it.
  auto long_dlc = cycle(2);
  long_dlc[1].raw_dlc = 12;
  expect_drop(long_dlc, 1, DropReason::kWrongDlc);
  auto empty = cycle(2);
  empty[0].len = 0;
  RadarCycleAssembler assembler(RadarCycleConfig{});
  EXPECT_EQ(assembler.add_frame(empty[0]), kIgnored);  // no cycle open: counted, nothing dropped
  EXPECT_EQ(assembler.stats().wrong_dlc_frames, 1U);
  EXPECT_EQ(assembler.stats().dropped.total(), 0U);
}

// After a drop, and at start-up in the middle of a cycle, frames are skipped until a mux 0.
TEST(SmartmicroDrops, FramesSkippedUntilTheNextHeader) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  auto frames = cycle(4);
  const std::vector<CanFrame> tail(frames.begin() + part_b(1), frames.end());
  for (const CanFrame& f : tail) EXPECT_EQ(assembler.add_frame(f), kIgnored);
  EXPECT_EQ(assembler.stats().frames_skipped, tail.size());

  frames.erase(frames.begin() + part_a(1));
  const std::vector<FrameResult> results = feed(assembler, frames);
  EXPECT_EQ(results[part_a(1)], dropped(DropReason::kTargetMissing));
  for (std::size_t i = part_a(1) + 1; i < results.size(); ++i) EXPECT_EQ(results[i], kIgnored);
  EXPECT_EQ(feed(assembler, cycle(1)).back(), kComplete);
}

TEST(SmartmicroDrops, EachReasonHasItsOwnCounter) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  auto feed_cycle = [&](std::vector<CanFrame> frames) { feed(assembler, frames); };
  feed_cycle(without(cycle(2), 1));  // header out of order
  auto beyond = cycle(1);
  beyond[part_a(0)].id = kBase + 2;
  feed_cycle(beyond);  // target beyond count
  auto twice = cycle(1);
  feed_cycle(with(twice, part_b(0), twice[part_a(0)]));  // target repeated
  feed_cycle(without(cycle(1), part_a(0)));              // target missing
  auto cut = cycle(1);
  cut.pop_back();
  feed_cycle(cut);
  // Its mux 0 ends the cut cycle (new header before completion); then a wrong DLC.
  auto dlc = cycle(1);
  dlc[1].len = 3;
  feed_cycle(dlc);
  const CycleDropCounts& d = assembler.stats().dropped;
  EXPECT_EQ(d.header_out_of_order, 1U);
  EXPECT_EQ(d.target_beyond_count, 1U);
  EXPECT_EQ(d.target_repeated, 1U);
  EXPECT_EQ(d.target_missing, 1U);
  EXPECT_EQ(d.new_header_before_completion, 1U);
  EXPECT_EQ(d.wrong_dlc, 1U);
  EXPECT_EQ(d.total(), 6U);
  EXPECT_EQ(assembler.stats().cycles_complete, 0U);
  EXPECT_EQ(assembler.stats().wrong_dlc_frames, 1U);
}

TEST(SmartmicroDrops, ReasonNames) {
  EXPECT_EQ(to_string(DropReason::kTargetMissing), "target frame missing");
  EXPECT_EQ(to_string(DropReason::kNewHeaderBeforeCompletion), "new header before completion");
}

}  // namespace
}  // namespace lrodom::test::smartmicro
