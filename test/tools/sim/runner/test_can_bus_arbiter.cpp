#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "tools/sim/runner/can_bus_arbiter.hpp"

namespace lrodom::sim {
namespace {

using drivers::can::CanFrame;

CanFrame data_frame(std::uint32_t id, std::uint8_t fill) {
  CanFrame f;
  f.id = id;
  f.len = 8;
  for (std::size_t i = 0; i < 8; ++i) f.data[i] = fill;
  return f;
}

struct Recorder {
  std::vector<CanFrame> frames;
  CanBusArbiter::FrameSink sink() {
    return [this](const CanFrame& f) { frames.push_back(f); };
  }
};

// At 1 Mbit/s a bit is 1 us. A frame received at EOF leaves the bus busy for the 3 bits of
// intermission more, so the next one starts bits(previous) us after the previous start.
constexpr core::TimeNs kUs = 1'000;

TEST(CanBusArbiter, LowerIdOfAnotherNodeSlipsBetweenTheFramesOfALongList) {
  Recorder rec;
  CanBusArbiter bus(2, 1'000'000, rec.sink());
  const CanFrame a0 = data_frame(0x400, 0x11), a1 = data_frame(0x401, 0x22),
                 a2 = data_frame(0x402, 0x33), b = data_frame(0x005, 0x44);
  bus.queue(1, 0, a0);
  bus.queue(1, 0, a1);
  bus.queue(1, 0, a2);
  bus.queue(0, 50 * kUs, b);  // ready while a0 is on the bus
  bus.flush();

  ASSERT_EQ(rec.frames.size(), 4u);
  EXPECT_EQ(rec.frames[0].id, 0x400u);
  EXPECT_EQ(rec.frames[1].id, 0x005u);  // wins arbitration against 0x401 once a0 is done
  EXPECT_EQ(rec.frames[2].id, 0x401u);
  EXPECT_EQ(rec.frames[3].id, 0x402u);
  const auto bits = [](const CanFrame& f) { return static_cast<core::TimeNs>(can_frame_bits(f)); };
  core::TimeNs start = 0;
  for (const CanFrame& f : rec.frames) {
    const CanFrame& sent = f.id == 0x400 ? a0 : f.id == 0x401 ? a1 : f.id == 0x402 ? a2 : b;
    EXPECT_EQ(f.time_ns, start + (bits(sent) - 3) * kUs) << std::hex << f.id;
    start += bits(sent) * kUs;
  }
  // a2, ready at 0, waited longest: for a0, b and a1 to leave the bus.
  EXPECT_EQ(bus.max_wait_ns(), (bits(a0) + bits(b) + bits(a1)) * kUs);
  EXPECT_EQ(bus.bits_sent(), static_cast<std::uint64_t>(bits(a0) + bits(a1) + bits(a2) + bits(b)));
}

TEST(CanBusArbiter, AFrameThatStartsAfterTheHorizonWaitsForLaterArrivals) {
  Recorder rec;
  CanBusArbiter bus(2, 1'000'000, rec.sink());
  bus.queue(1, 1000 * kUs, data_frame(0x400, 0));
  bus.send_until(999 * kUs);
  EXPECT_TRUE(rec.frames.empty());
  EXPECT_EQ(bus.queued(), 1u);
  // A lower id queued for the same instant still wins, since nothing was sent early.
  bus.queue(0, 1000 * kUs, data_frame(0x010, 0));
  bus.send_until(1000 * kUs);
  ASSERT_EQ(rec.frames.size(), 1u);
  EXPECT_EQ(rec.frames[0].id, 0x010u);
  bus.flush();
  ASSERT_EQ(rec.frames.size(), 2u);
  EXPECT_EQ(rec.frames[1].id, 0x400u);
}

TEST(CanBusArbiter, ANodeKeepsItsOwnOrderWhateverTheIds) {
  // One transmit FIFO per node: a node that queued a high id first sends it first.
  Recorder rec;
  CanBusArbiter bus(1, 500'000, rec.sink());
  bus.queue(0, 0, data_frame(0x300, 0));
  bus.queue(0, 0, data_frame(0x100, 0));
  bus.flush();
  ASSERT_EQ(rec.frames.size(), 2u);
  EXPECT_EQ(rec.frames[0].id, 0x300u);
  EXPECT_EQ(rec.frames[1].id, 0x100u);
  // At 500 kbit/s a bit is 2 us.
  EXPECT_EQ(rec.frames[0].time_ns,
            2 * kUs * (static_cast<core::TimeNs>(can_frame_bits(data_frame(0x300, 0))) - 3));
}

TEST(CanBusArbiter, FramesReadyTogetherGoOutInArbitrationOrder) {
  // One frame per node, all ready at 10 us: the lowest arbitration key goes first each time the
  // bus falls idle. An extended frame of base id 0x005 beats 0x032; a data frame beats a remote
  // frame of its id.
  Recorder rec;
  CanBusArbiter bus(5, 1'000'000, rec.sink());
  CanFrame remote = data_frame(0x401, 0);
  remote.flags = drivers::can::kRemote;
  remote.len = 1;
  CanFrame extended = data_frame(0x005 << 18, 3);
  extended.flags = drivers::can::kExtendedId;
  const std::array<CanFrame, 5> frames{data_frame(0x400, 1), data_frame(0x032, 2), remote,
                                       data_frame(0x401, 4), extended};
  for (std::size_t i = 0; i < frames.size(); ++i) bus.queue(i, 10 * kUs, frames[i]);
  bus.flush();
  ASSERT_EQ(rec.frames.size(), 5u);
  EXPECT_EQ(rec.frames[0].id, std::uint32_t{0x005 << 18});
  EXPECT_EQ(rec.frames[1].id, 0x032u);
  EXPECT_EQ(rec.frames[2].id, 0x400u);
  EXPECT_EQ(rec.frames[3].id, 0x401u);
  EXPECT_FALSE(rec.frames[3].remote());
  EXPECT_TRUE(rec.frames[4].remote());
  core::TimeNs start = 10 * kUs;
  for (const CanFrame& f : rec.frames) {
    const auto bits = static_cast<core::TimeNs>(can_frame_bits(f));
    EXPECT_EQ(f.time_ns, start + (bits - 3) * kUs);
    start += bits * kUs;
  }
}

TEST(CanBusArbiter, EqualIdsOnTwoNodesGoToTheLowerNodeFirst) {
  Recorder rec;
  CanBusArbiter bus(3, 1'000'000, rec.sink());
  bus.queue(2, 0, data_frame(0x10, 1));
  bus.queue(1, 0, data_frame(0x10, 2));
  bus.queue(0, 0, data_frame(0x08, 3));
  bus.flush();
  ASSERT_EQ(rec.frames.size(), 3u);
  EXPECT_EQ(rec.frames[0].data[0], 3);
  EXPECT_EQ(rec.frames[1].data[0], 2);
  EXPECT_EQ(rec.frames[2].data[0], 1);
}

TEST(CanBusArbiter, RefusesABusWithoutNodes) {
  EXPECT_THROW(CanBusArbiter(0, 1'000'000, [](const CanFrame&) {}), std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::sim
