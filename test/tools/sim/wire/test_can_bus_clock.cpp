#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "tools/sim/wire/can_bus_clock.hpp"

namespace lrodom::sim {
namespace {

using drivers::can::CanFrame;

CanFrame frame(std::uint32_t id, std::vector<std::uint8_t> data, std::uint8_t flags = 0) {
  CanFrame f;
  f.id = id;
  f.flags = flags;
  f.len = static_cast<std::uint8_t>(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) f.data[i] = data[i];
  return f;
}

TEST(CanFrameBits, AllZeroEightByteStandardFrame) {
  // Id 0, 8 zero bytes. Unstuffed from SOF: 15 zeros (SOF, 11 id bits, RTR, IDE, r0), DLC 1000,
  // 64 zeros, then the CRC-15 of those 83 bits, 0x145B = 001 0100 0101 1011 (worked out with a
  // separate bitwise implementation of the polynomial 0x4599 division).
  // Stuffing: the first 15 zeros take a stuff bit after each 5 (3 bits): 00000 1 00000 1 00000 1;
  // then DLC's 1 (a run of 2 ones with the stuff bit before it), then 3 + 64 + 2 = 69 zeros up to
  // the CRC's first 1, one stuff bit after each 5 of them: 13 bits. The rest of the CRC,
  // 1010001011011, has no run of 5. 98 bits + 16 stuff bits = 114, + CRC delimiter, ACK slot and
  // delimiter, EOF (10) and intermission (3) = 127 bits.
  const CanFrame f = frame(0, {0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(can_crc15(f), 0x145B);
  EXPECT_EQ(can_frame_bits(f), 127u);
}

TEST(CanFrameBits, AllOnesEightByteStandardFrame) {
  // Id 7FF, 8 bytes FF: SOF 0, then 11 ones, which take a stuff 0 after the 5th and the 10th (2
  // bits); RTR, IDE, r0 = 000 and DLC 1000 have no run of 5; then 64 ones, and the CRC 0x4C89 =
  // 100 1100 1000 1001 whose first 1 makes the run 65 ones long: a stuff 0 after each 5, 13 bits.
  // The rest of the CRC, 00110010001001, has no run of 5. 98 + 15 = 113 stuffed bits, 126 in all.
  const CanFrame f = frame(0x7FF, {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF});
  EXPECT_EQ(can_crc15(f), 0x4C89);
  EXPECT_EQ(can_frame_bits(f), 126u);
}

TEST(CanFrameBits, EveryFrameLiesBetweenUnstuffedAndWorstCaseLength) {
  // Unstuffed, a standard frame has 8n + 47 bits and an extended one 8n + 67; stuffing adds at
  // most floor((34 + 8n - 1) / 4) and floor((54 + 8n - 1) / 4) bits (Davis, Burns, Bril, Lukkien,
  // "Controller Area Network (CAN) schedulability analysis: refuted, revisited and revised",
  // Real-Time Systems 35, 2007, eq. 2 and 3).
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20000; ++trial) {
    const bool extended = trial % 2 == 1;
    const auto n = static_cast<std::uint8_t>(rng() % 9);
    CanFrame f = frame(static_cast<std::uint32_t>(rng()) & (extended ? 0x1FFFFFFF : 0x7FF), {},
                       extended ? std::uint8_t{drivers::can::kExtendedId} : std::uint8_t{0});
    f.len = n;
    // Bytes biased to long runs, where stuffing matters.
    for (std::size_t i = 0; i < n; ++i) {
      f.data[i] = rng() % 3 == 0 ? 0x00 : (rng() % 2 ? 0xFF : static_cast<std::uint8_t>(rng()));
    }
    const unsigned base = 8u * n + (extended ? 67u : 47u);
    const unsigned worst = base + (8u * n + (extended ? 54u : 34u) - 1u) / 4u;
    const unsigned bits = can_frame_bits(f);
    ASSERT_GE(bits, base);
    ASSERT_LE(bits, worst);
  }
}

TEST(CanFrameBits, RemoteFrameSendsNoData) {
  // A remote frame asking for 4 bytes sends DLC 0100 and no data field: 47 bits unstuffed, at
  // most floor(33 / 4) = 8 stuff bits.
  const unsigned bits = can_frame_bits(frame(0x401, {0, 0, 0, 0}, drivers::can::kRemote));
  EXPECT_GE(bits, 47u);
  EXPECT_LE(bits, 55u);
}

TEST(CanBusClock, FramesGoBackToBackAtTheBitRate) {
  CanBusClock bus(500'000);                               // 2 us per bit
  const CanFrame f = frame(0, {0, 0, 0, 0, 0, 0, 0, 0});  // 127 bits, from the case above
  // Queued at 1 ms on an idle bus: ends its EOF 124 bits later, the bus is free 3 bits after.
  EXPECT_EQ(bus.schedule(1'000'000, f), 1'000'000 + 124 * 2'000);
  EXPECT_EQ(bus.bus_free(), 1'000'000 + 127 * 2'000);
  // Queued while the bus is busy: starts right after the intermission.
  EXPECT_EQ(bus.schedule(1'000'100, f), 1'000'000 + (127 + 124) * 2'000);
  // Queued after the bus went idle: starts when queued.
  EXPECT_EQ(bus.schedule(5'000'000, f), 5'000'000 + 124 * 2'000);
}

TEST(CanBusClock, DefaultIsOneMegabitAndZeroIsRefused) {
  CanBusClock bus;
  EXPECT_EQ(bus.bits_duration(127), 127'000);
  EXPECT_EQ(CanBusClock(833'333).bits_duration(1), 1'200);
  EXPECT_THROW(CanBusClock(0), std::invalid_argument);
}

TEST(CanArbitration, StandardBeatsExtendedOfTheSameBaseId) {
  const CanFrame standard = frame(0x123, {});
  const CanFrame standard_remote = frame(0x123, {}, drivers::can::kRemote);
  const CanFrame extended = frame(0x123u << 18, {}, drivers::can::kExtendedId);
  const CanFrame lower_extended = frame(0x122u << 18 | 0x3FFFF, {}, drivers::can::kExtendedId);
  EXPECT_LT(can_arbitration_key(standard), can_arbitration_key(standard_remote));
  EXPECT_LT(can_arbitration_key(standard_remote), can_arbitration_key(extended));
  EXPECT_LT(can_arbitration_key(lower_extended), can_arbitration_key(standard));
}

}  // namespace
}  // namespace lrodom::sim
