// The sample assembler on hand-written frame sequences: complete groups, lost halves and
// leaders, bad frames, foreign frames; then a long synthetic stream through it.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <ostream>
#include <stdexcept>
#include <string>

#include "drivers/xsens/imu_sample_assembler.hpp"
#include "test/drivers/xsens/mti_test_stream.hpp"

namespace {

namespace xs = lrodom::drivers::xsens;
using lrodom::core::kNsPerMs;
using lrodom::core::kNsPerSec;
using lrodom::core::kNsPerUs;
using lrodom::core::TimeNs;
using lrodom::drivers::can::CanFrame;
using lrodom::test::mti_frame;
using lrodom::test::mti_int16_frame;
using lrodom::test::mti_u32_frame;
using xs::DropReason;
using xs::FrameOutcome;
using xs::FrameResult;

constexpr FrameResult kConsumed{FrameOutcome::kConsumed};
constexpr FrameResult kComplete{FrameOutcome::kSampleComplete};
constexpr FrameResult kNotMine{FrameOutcome::kNotMine};
constexpr TimeNs kT0 = 1'800'000'000LL * kNsPerSec;
constexpr TimeNs kPeriod = 2'500'000;  // 400 Hz, 25 ticks

}  // namespace

namespace lrodom::drivers::xsens {
void PrintTo(const FrameResult& r, std::ostream* os) {
  *os << static_cast<int>(r.outcome) << "/" << to_string(r.reason);
}
}  // namespace lrodom::drivers::xsens

namespace {

class Assembler : public ::testing::Test {
 protected:
  // Frames of group n, at kT0 + n periods: sample time 1000 + 25 n ticks.
  static CanFrame time(int n) { return mti_u32_frame(0x005, 1000u + 25u * n, at(n)); }
  static CanFrame counter(int n) {
    return mti_frame(0x006, {0x00, static_cast<std::uint8_t>(n)}, at(n) + 130 * kNsPerUs);
  }
  static CanFrame status(int n) { return mti_u32_frame(0x011, 0x40000003, at(n) + 260'000); }
  static CanFrame quaternion(int n) {
    return mti_int16_frame(0x021, {32767, 0, 16384, -32768}, at(n) + 390'000);
  }
  static CanFrame gyro(int n, int z = 512) {
    return mti_int16_frame(0x032, {1, -1, z}, at(n) + 520'000);
  }
  static CanFrame accel(int n, int x = 0) {
    return mti_int16_frame(0x034, {x, 0, 2511}, at(n) + 650'000);
  }
  static TimeNs at(int n) { return kT0 + n * kPeriod; }

  // time, gyro, accel of group n: the smallest complete group.
  void minimal_group(int n) {
    ASSERT_EQ(a_.add_frame(time(n)), kConsumed);
    ASSERT_EQ(a_.add_frame(gyro(n)), kConsumed);
    ASSERT_EQ(a_.add_frame(accel(n)), kComplete);
  }

  xs::ImuSampleAssembler a_{xs::ImuSampleAssemblerConfig{}};
};

TEST_F(Assembler, FullGroupInDefaultOrder) {
  EXPECT_EQ(a_.add_frame(time(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(counter(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(status(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(quaternion(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(0)), kComplete);
  const lrodom::core::ImuSample& s = a_.completed();
  EXPECT_EQ(s.time_ns, kT0);  // the first sample time maps onto its own frame's arrival
  EXPECT_EQ(s.sensor_time, 1000u);
  EXPECT_EQ(s.sequence, 0u);
  EXPECT_EQ(s.gyro_radps, (std::array<double, 3>{1.0 / 512, -1.0 / 512, 1.0}));
  EXPECT_EQ(s.accel_mps2, (std::array<double, 3>{0.0, 0.0, 9.80859375}));
  EXPECT_TRUE(s.has_orientation);
  EXPECT_EQ(s.orientation_wxyz, (std::array<double, 4>{32767.0 / 32768, 0.0, 0.5, -1.0}));
  EXPECT_EQ(s.status, 0x40000003u);
  EXPECT_EQ(a_.stats().samples, 1u);
  EXPECT_EQ(a_.stats().frames, 6u);
}

TEST_F(Assembler, WithoutSampleTimeGroupsGoByCounterAndReceiveTime) {
  xs::ImuSampleAssemblerConfig config;
  config.sensor_sends_sample_time = false;
  config.latency_ns = 100 * kNsPerUs;
  xs::ImuSampleAssembler a(config);
  for (int n = 0; n < 3; ++n) {
    ASSERT_EQ(a.add_frame(counter(n)), kConsumed);
    ASSERT_EQ(a.add_frame(gyro(n)), kConsumed);
    ASSERT_EQ(a.add_frame(accel(n)), kComplete);
    EXPECT_EQ(a.completed().sequence, n);
    // The counter frame's receive time (at(n) + 130 us) minus the 100 us latency.
    EXPECT_EQ(a.completed().time_ns, at(n) + 30 * kNsPerUs);
  }
  EXPECT_EQ(a.stats().no_sample_time, 0u);
  // The same groups with sample time expected are dropped: their time cannot be mapped.
  ASSERT_EQ(a_.add_frame(counter(0)), kConsumed);
  ASSERT_EQ(a_.add_frame(gyro(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(0)).reason, DropReason::kNoSampleTime);
}

TEST_F(Assembler, NextSampleTimeIsMappedAlongTheSensorClock) {
  minimal_group(0);
  // 2.5 ms of sensor time later, received 0.3 ms late relative to group 0: the min filter
  // attributes the extra to delay.
  EXPECT_EQ(a_.add_frame(mti_u32_frame(0x005, 1025, kT0 + kPeriod + 300'000)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(1)), kComplete);
  EXPECT_EQ(a_.completed().time_ns, kT0 + kPeriod);
  EXPECT_EQ(a_.completed().sensor_time, 1025u);
}

TEST_F(Assembler, HalvesInEitherOrderAndCounterFirst) {
  EXPECT_EQ(a_.add_frame(counter(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(time(0)), kConsumed);  // joins the counter's group
  EXPECT_EQ(a_.add_frame(accel(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(0)), kComplete);
  EXPECT_EQ(a_.completed().sensor_time, 1000u);
  EXPECT_EQ(a_.completed().sequence, 0u);
  EXPECT_EQ(a_.stats().incomplete_dropped, 0u);
}

TEST_F(Assembler, MissingAccelerationDropsThatSampleOnly) {
  EXPECT_EQ(a_.add_frame(time(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(counter(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(0)), kConsumed);
  // Acceleration of group 0 lost.
  EXPECT_EQ(a_.add_frame(time(1)), kConsumed);
  EXPECT_EQ(a_.stats().incomplete_dropped, 1u);
  EXPECT_EQ(a_.add_frame(counter(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(1)), kComplete);
  EXPECT_EQ(a_.completed().sensor_time, 1025u);
  EXPECT_EQ(a_.completed().sequence, 1u);
  EXPECT_EQ(a_.stats().samples, 1u);
}

TEST_F(Assembler, MissingRateOfTurnDropsThatSampleOnly) {
  EXPECT_EQ(a_.add_frame(time(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(counter(1)), kConsumed);  // a leader of the next group closes it
  EXPECT_EQ(a_.add_frame(time(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(1)), kComplete);
  EXPECT_EQ(a_.stats().incomplete_dropped, 1u);
  EXPECT_EQ(a_.stats().samples, 1u);
}

TEST_F(Assembler, LostLeadersDropTheLeaderlessGroup) {
  EXPECT_EQ(a_.add_frame(time(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(status(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(0)), kComplete);
  // Group 1's sample time and counter lost: its status repeats a field group 0 holds.
  EXPECT_EQ(a_.add_frame(status(1)), xs::dropped(DropReason::kNoGroup));
  EXPECT_EQ(a_.add_frame(gyro(1)), xs::dropped(DropReason::kNoGroup));
  EXPECT_EQ(a_.add_frame(accel(1)), xs::dropped(DropReason::kNoGroup));
  EXPECT_EQ(a_.stats().no_group, 3u);
  EXPECT_EQ(a_.stats().incomplete_dropped, 0u);  // group 0 was complete
  minimal_group(2);
  EXPECT_EQ(a_.completed().sensor_time, 1050u);
}

TEST_F(Assembler, RepeatedHalfClosesAnIncompleteGroup) {
  EXPECT_EQ(a_.add_frame(time(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(0)), kConsumed);
  // Group 0's acceleration and group 1's sample time lost.
  EXPECT_EQ(a_.add_frame(gyro(1)), xs::dropped(DropReason::kNoGroup));
  EXPECT_EQ(a_.add_frame(accel(1)), xs::dropped(DropReason::kNoGroup));
  EXPECT_EQ(a_.stats().incomplete_dropped, 1u);
  minimal_group(2);
}

TEST_F(Assembler, DataBeforeTheFirstLeaderIsDropped) {
  // Started listening in the middle of a group.
  EXPECT_EQ(a_.add_frame(quaternion(0)), xs::dropped(DropReason::kNoGroup));
  EXPECT_EQ(a_.add_frame(gyro(0)), xs::dropped(DropReason::kNoGroup));
  EXPECT_EQ(a_.add_frame(accel(0)), xs::dropped(DropReason::kNoGroup));
  minimal_group(1);
  EXPECT_EQ(a_.stats().no_group, 3u);
  EXPECT_EQ(a_.stats().incomplete_dropped, 0u);
}

TEST_F(Assembler, WithoutSampleTimeTheSampleIsDropped) {
  EXPECT_EQ(a_.add_frame(counter(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(0)), xs::dropped(DropReason::kNoSampleTime));
  EXPECT_EQ(a_.stats().no_sample_time, 1u);
  minimal_group(1);
  EXPECT_EQ(a_.stats().incomplete_dropped, 0u);
}

TEST_F(Assembler, OptionalFieldsAttachOnlyBeforeCompletion) {
  minimal_group(0);
  EXPECT_FALSE(a_.completed().has_orientation);
  EXPECT_EQ(a_.completed().orientation_wxyz, (std::array<double, 4>{1.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(a_.completed().status, 0u);
  EXPECT_EQ(a_.add_frame(quaternion(0)), xs::dropped(DropReason::kAfterComplete));
  EXPECT_EQ(a_.add_frame(status(0)), xs::dropped(DropReason::kAfterComplete));
  EXPECT_EQ(a_.stats().after_complete, 2u);
  // A group's optional fields do not leak into the next.
  EXPECT_EQ(a_.add_frame(time(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(quaternion(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(1)), kComplete);
  EXPECT_TRUE(a_.completed().has_orientation);
  minimal_group(2);
  EXPECT_FALSE(a_.completed().has_orientation);
}

TEST_F(Assembler, OutOfRangeValuesAreDropped) {
  // 100 m/s^2 = 25600 and 35 rad/s = 17920 exactly are in range; one LSB more is not.
  EXPECT_EQ(a_.add_frame(time(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(0, -17920)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(0, 25600)), kComplete);
  EXPECT_EQ(a_.completed().accel_mps2[0], 100.0);
  EXPECT_EQ(a_.completed().gyro_radps[2], -35.0);

  EXPECT_EQ(a_.add_frame(time(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(1, 25601)), xs::dropped(DropReason::kOutOfRange));
  EXPECT_EQ(a_.add_frame(time(2)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(2, -17921)), xs::dropped(DropReason::kOutOfRange));
  EXPECT_EQ(a_.add_frame(accel(2, -25601)), xs::dropped(DropReason::kOutOfRange));
  minimal_group(3);
  EXPECT_EQ(a_.stats().out_of_range, 3u);
  EXPECT_EQ(a_.stats().incomplete_dropped, 2u);
  EXPECT_EQ(a_.stats().samples, 2u);
}

TEST_F(Assembler, WrongDlcIsDropped) {
  EXPECT_EQ(a_.add_frame(time(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(mti_frame(0x034, {0, 0, 0, 0, 0x09})), xs::dropped(DropReason::kWrongDlc));
  EXPECT_EQ(a_.add_frame(mti_frame(0x005, {0, 0, 1})), xs::dropped(DropReason::kWrongDlc));
  EXPECT_EQ(a_.add_frame(mti_frame(0x001, {})), xs::dropped(DropReason::kWrongDlc));
  CanFrame dlc9 = quaternion(0);
  dlc9.raw_dlc = 9;  // 8 data bytes, DLC 9
  EXPECT_EQ(a_.add_frame(dlc9), xs::dropped(DropReason::kWrongDlc));
  CanFrame long_len = gyro(0);
  long_len.len = 12;  // no classic frame is this long
  EXPECT_EQ(a_.add_frame(long_len), xs::dropped(DropReason::kWrongDlc));
  EXPECT_EQ(a_.stats().wrong_dlc, 5u);
  // The group is still open and completes.
  EXPECT_EQ(a_.add_frame(gyro(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(0)), kComplete);
}

TEST_F(Assembler, ForeignFramesAreNotMine) {
  CanFrame other_id = gyro(0);
  other_id.id = 0x033;
  CanFrame other_bus = time(0);
  other_bus.bus = 1;
  CanFrame extended = time(0);
  extended.flags = lrodom::drivers::can::kExtendedId;
  CanFrame error = time(0);
  error.flags = lrodom::drivers::can::kError;
  for (const CanFrame& f : {other_id, other_bus, extended, error}) {
    EXPECT_EQ(a_.add_frame(f), kNotMine);
  }
  EXPECT_EQ(a_.stats().frames, 0u);
}

TEST_F(Assembler, RemoteAndFdFramesOnOurIdsAreDropped) {
  CanFrame remote = mti_frame(0x032, {});
  remote.flags = lrodom::drivers::can::kRemote;
  CanFrame fd = accel(0);
  fd.flags = lrodom::drivers::can::kFd;
  EXPECT_EQ(a_.add_frame(remote), xs::dropped(DropReason::kNotClassic));
  EXPECT_EQ(a_.add_frame(fd), xs::dropped(DropReason::kNotClassic));
  EXPECT_EQ(a_.stats().not_classic, 2u);
}

TEST_F(Assembler, ErrorFramesAreCountedOutsideGroups) {
  EXPECT_FALSE(a_.last_error().has_value());
  EXPECT_EQ(a_.add_frame(time(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(mti_frame(0x001, {0x05})), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(0)), kComplete);
  EXPECT_EQ(a_.stats().sensor_errors, 1u);
  EXPECT_EQ(a_.last_error(), 5u);
}

TEST_F(Assembler, SampleTimeWrapIsSeamless) {
  EXPECT_EQ(a_.add_frame(mti_u32_frame(0x005, 0xFFFFFFF0u, kT0)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(0)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(0)), kComplete);
  // 25 ticks later: 0xFFFFFFF0 + 25 wraps to 9.
  EXPECT_EQ(a_.add_frame(mti_u32_frame(0x005, 9u, kT0 + kPeriod)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(1)), kComplete);
  EXPECT_EQ(a_.completed().time_ns, kT0 + kPeriod);
  EXPECT_EQ(a_.completed().sensor_time, 9u);
  EXPECT_EQ(a_.stats().clock.restarts(), 0u);
}

TEST_F(Assembler, TimeThatGoesBackIsDroppedUnlessTheClockRestarted) {
  minimal_group(0);
  // Received 3 ms before group 0 (a log merged out of order): mapped before group 0's time.
  EXPECT_EQ(a_.add_frame(mti_u32_frame(0x005, 1025, kT0 - 3 * kNsPerMs)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(1)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(1)), xs::dropped(DropReason::kTimeNotIncreasing));
  EXPECT_EQ(a_.stats().time_not_increasing, 1u);
  // The host clock steps 5 s back: the mapper restarts, and the earlier time is accepted.
  EXPECT_EQ(a_.add_frame(mti_u32_frame(0x005, 1050, kT0 - 5 * kNsPerSec)), kConsumed);
  EXPECT_EQ(a_.add_frame(gyro(2)), kConsumed);
  EXPECT_EQ(a_.add_frame(accel(2)), kComplete);
  EXPECT_EQ(a_.completed().time_ns, kT0 - 5 * kNsPerSec);
  EXPECT_EQ(a_.stats().clock.jumps_early, 1u);
}

TEST(AssemblerConfig, CustomIdsLatencyAndExtendedIds) {
  xs::ImuSampleAssemblerConfig config;
  config.extended_ids = true;
  config.bus = 2;
  config.latency_ns = kNsPerMs;
  config.ids = {.error = 0x18FF0001,
                .sample_time = 0x18FF0005,
                .group_counter = 0x18FF0006,
                .status_word = 0x18FF0011,
                .quaternion = 0x18FF0021,
                .rate_of_turn = 0x18FF0032,
                .acceleration = 0x18FF0034};
  xs::ImuSampleAssembler a(config);
  EXPECT_TRUE(a.claims(0x18FF0032));
  EXPECT_FALSE(a.claims(0x032));
  auto ours = [](CanFrame f) {
    f.id |= 0x18FF0000;
    f.flags = lrodom::drivers::can::kExtendedId;
    f.bus = 2;
    return f;
  };
  EXPECT_EQ(a.add_frame(mti_u32_frame(0x005, 7, kT0)), kNotMine);  // standard id
  EXPECT_EQ(a.add_frame(ours(mti_u32_frame(0x005, 7, kT0))), kConsumed);
  EXPECT_EQ(a.add_frame(ours(mti_int16_frame(0x032, {0, 0, 0}))), kConsumed);
  EXPECT_EQ(a.add_frame(ours(mti_int16_frame(0x034, {0, 0, 0}))), kComplete);
  EXPECT_EQ(a.completed().time_ns, kT0 - kNsPerMs);  // the latency is subtracted
}

TEST(AssemblerConfig, ClaimsExactlyTheDefaultIds) {
  const xs::ImuSampleAssembler a{xs::ImuSampleAssemblerConfig{}};
  for (std::uint32_t id = 0; id <= 0x7FF; ++id) {
    const bool mine = id == 0x001 || id == 0x005 || id == 0x006 || id == 0x011 || id == 0x021 ||
                      id == 0x032 || id == 0x034;
    EXPECT_EQ(a.claims(id), mine) << id;
  }
}

TEST(AssemblerConfig, RejectsBadConfiguration) {
  auto message = [](auto edit) -> std::string {
    xs::ImuSampleAssemblerConfig c;
    edit(c);
    try {
      xs::ImuSampleAssembler a(c);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(message([](auto&) {}), "accepted");
  EXPECT_EQ(message([](auto& c) { c.ids.acceleration = 0x032; }),
            "xsens.ids.acceleration: 0x32 is already the id of rate_of_turn");
  EXPECT_EQ(message([](auto& c) { c.ids.quaternion = 0x800; }),
            "xsens.ids.quaternion: 0x800 is not an 11-bit CAN id");
  EXPECT_EQ(message([](auto& c) { c.max_acceleration_mps2 = -1.0; }),
            "xsens.max_acceleration_mps2: -1.000000 is not a positive finite limit");
  EXPECT_EQ(message([](auto& c) { c.latency_ns = -1; }),
            "xsens.latency_ns: -1 is not in 0..1000000000");
  EXPECT_EQ(message([](auto& c) { c.clock.bucket_count = 1; }),
            "clock.bucket_count: 1 is not allowed (3..64)");
}

TEST(AssemblerStream, TwoMinutesOfDriftingDelayedSamples) {
  // 400 Hz for 120 s, sensor clock 50 ppm slow, exponential delays and 5 ms outliers.
  lrodom::test::SyntheticMtiClock clock;
  constexpr std::int64_t kGroups = 120 * 400;
  const auto frames = lrodom::test::mti_stream(clock, kGroups);
  xs::ImuSampleAssembler a{xs::ImuSampleAssemblerConfig{}};
  std::int64_t k = 0;
  TimeNs previous = 0;
  TimeNs worst = 0;
  for (const CanFrame& f : frames) {
    const FrameResult r = a.add_frame(f);
    ASSERT_NE(r.outcome, FrameOutcome::kDropped) << to_string(r.reason);
    if (r.outcome != FrameOutcome::kSampleComplete) continue;
    const lrodom::core::ImuSample& s = a.completed();
    EXPECT_EQ(s.sequence, static_cast<std::uint16_t>(k));
    EXPECT_EQ(s.sensor_time, clock.ticks(k));
    if (k > 0) {
      EXPECT_GT(s.time_ns, previous);
    }
    if (a.clock().fitted()) {
      worst = std::max(worst, std::abs(s.time_ns - clock.earliest_arrival(k)));
    }
    previous = s.time_ns;
    ++k;
  }
  EXPECT_EQ(k, kGroups);
  EXPECT_LT(worst, 25 * kNsPerUs);  // the bound of test_clock_mapper.cpp
  EXPECT_GT(a.stats().clock.delayed, 0u);
  EXPECT_EQ(a.stats().clock.restarts(), 0u);
  EXPECT_EQ(a.stats().frames, frames.size());
}

}  // namespace
