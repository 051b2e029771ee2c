// The clock mapper on a synthetic sensor clock with known offset and drift, behind a bus with
// random positive delays. The truth is each frame's delay-free arrival time (mti_test_stream.hpp),
// which is what a min filter can recover: any constant latency before it is unobservable.
//
// Error bound once the first line is fitted (after ~3 s), 25 us. Where it comes from, at 400 Hz
// and the default 1 s sub-windows: (1) a sub-window's minimum over 400 exponential delays (mean
// 300 us) sits above the floor by 0.75 us on average and rarely by more than 5 us; (2) the first
// three sub-windows chose their minima before any slope was known, so under drift they pick a
// frame near one end with a few more microseconds of delay (up to 10 us at 100 ppm) until they
// leave the 16 s window; (3) the slope is then right to 0.01 ppm, so extrapolating through the
// open sub-window (1 s) adds nothing measurable; (4) the synthetic drift is linear, so the line
// fits it exactly. Measured: 10.4 us at worst (first fit, -100 ppm), 0.3..3 us in steady state;
// 25 us leaves margin for other random draws. The raw receive times are off by up to 7 ms.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <tuple>

#include "drivers/clock/clock_mapper.hpp"
#include "drivers/xsens/mti_can_fields.hpp"
#include "test/drivers/xsens/mti_test_stream.hpp"

namespace {

namespace xs = lrodom::drivers::xsens;
using lrodom::core::kNsPerMs;
using lrodom::core::kNsPerSec;
using lrodom::core::kNsPerUs;
using lrodom::core::TimeNs;
using lrodom::test::DelayModel;
using lrodom::test::SyntheticMtiClock;

constexpr TimeNs kBoundNs = 25 * kNsPerUs;
constexpr std::int64_t kPerSecond = 400;

lrodom::drivers::ClockMapperConfig mti_config() {
  return lrodom::drivers::ClockMapperConfig{.tick_ns = xs::kSampleTimeTickNs};
}

// Feeds the sample time frames of a SyntheticMtiClock to a mapper, arrivals kept in order (a
// long delay holds up the frames behind it, as on a bus), and measures the mapped times.
class MapperRun {
 public:
  explicit MapperRun(const SyntheticMtiClock& clock,
                     const lrodom::drivers::ClockMapperConfig& config = mti_config())
      : clock_(clock), delays_(clock), mapper_(config) {}

  struct Step {
    lrodom::drivers::ClockMapping mapping;
    TimeNs error_ns;  // mapped minus truth
    TimeNs receive_ns;
    bool outlier;
  };

  // Sample k, received `extra_ns` later than the delay model says.
  Step step(std::int64_t k, TimeNs extra_ns = 0) {
    bool outlier = false;
    const TimeNs due = clock_.earliest_arrival(k) + delays_.next(outlier) + extra_ns;
    last_receive_ = started_ ? std::max(due, last_receive_ + 6 * 130 * kNsPerUs) : due;
    started_ = true;
    const lrodom::drivers::ClockMapping m = mapper_.observe(clock_.ticks(k), last_receive_);
    return {m, m.host_ns - clock_.earliest_arrival(k), last_receive_, outlier};
  }

  struct Summary {
    TimeNs max_error_ns = 0;         // |mapped - truth| once the mapper has fitted
    TimeNs max_warmup_error_ns = 0;  // before that, after the first 0.1 s
    TimeNs max_jitter_ns = 0;        // receive - truth: what the raw times would carry
    std::int64_t outliers = 0;
  };

  // Samples [from, to), each received `extra_ns` late.
  Summary steps(std::int64_t from, std::int64_t to, TimeNs extra_ns = 0) {
    Summary s;
    for (std::int64_t k = from; k < to; ++k) {
      const Step r = step(k, extra_ns);
      const TimeNs e = std::abs(r.error_ns);
      if (mapper_.fitted()) {
        s.max_error_ns = std::max(s.max_error_ns, e);
      } else if (k - from > kPerSecond / 10) {
        s.max_warmup_error_ns = std::max(s.max_warmup_error_ns, e);
      }
      s.max_jitter_ns = std::max(s.max_jitter_ns, r.receive_ns - clock_.earliest_arrival(k));
      s.outliers += r.outlier ? 1 : 0;
    }
    return s;
  }

  const lrodom::drivers::ClockMapper& mapper() const { return mapper_; }
  SyntheticMtiClock& clock() { return clock_; }

 private:
  SyntheticMtiClock clock_;
  DelayModel delays_;
  lrodom::drivers::ClockMapper mapper_;
  TimeNs last_receive_ = 0;
  bool started_ = false;
};

TEST(ClockMapper, FirstObservationMapsToItsReceiveTime) {
  lrodom::drivers::ClockMapper m(mti_config());
  const lrodom::drivers::ClockMapping r = m.observe(5000, 42 * kNsPerSec);
  EXPECT_EQ(r.host_ns, 42 * kNsPerSec);
  EXPECT_EQ(r.status, lrodom::drivers::ClockStatus::kStarted);
  EXPECT_FALSE(m.fitted());
  // No delay yet: the next frame maps exactly onto the sensor's own elapsed time.
  const lrodom::drivers::ClockMapping n = m.observe(5025, 42 * kNsPerSec + 2'600'000);
  EXPECT_EQ(n.host_ns, 42 * kNsPerSec + 2'500'000);
  EXPECT_EQ(n.status, lrodom::drivers::ClockStatus::kTracking);
}

// Drift in ppm, and the seed of the delays.
class ClockMapperDrift : public ::testing::TestWithParam<std::tuple<double, std::uint64_t>> {};

TEST_P(ClockMapperDrift, FollowsDriftWithoutTheDelaysJitter) {
  SyntheticMtiClock clock;
  clock.skew = std::get<0>(GetParam()) * 1e-6;
  clock.seed = std::get<1>(GetParam());
  MapperRun run(clock);
  const MapperRun::Summary s = run.steps(0, 120 * kPerSecond);
  EXPECT_LT(s.max_error_ns, kBoundNs);
  // Before the first fit only the drift is missing: at most 100 ppm over 4 s.
  EXPECT_LT(s.max_warmup_error_ns, 450 * kNsPerUs);
  // The raw receive times carry the delays: milliseconds.
  EXPECT_GT(s.max_jitter_ns, 5 * kNsPerMs);
  EXPECT_GT(s.outliers, 300);  // 1 % of 48000
  EXPECT_NEAR(run.mapper().skew_ppm(), clock.skew * 1e6, 0.1);
  // Every 5 ms outlier is counted as delayed, and it is not the only one (an outlier holds up
  // the frames behind it; the exponential tail passes 1 ms 3.6 % of the time).
  EXPECT_GE(run.mapper().stats().delayed, static_cast<std::uint64_t>(s.outliers));
  EXPECT_EQ(run.mapper().stats().restarts(), 0u);
  RecordProperty("max_error_ns", std::to_string(s.max_error_ns));
  RecordProperty("max_warmup_error_ns", std::to_string(s.max_warmup_error_ns));
}

INSTANTIATE_TEST_SUITE_P(SkewsAndSeeds, ClockMapperDrift,
                         ::testing::Combine(::testing::Values(-100.0, -50.0, 0.0, 50.0, 100.0),
                                            ::testing::Values(1u, 2u, 3u)));

TEST(ClockMapper, BusOverloadForSecondsDoesNotPullTheLine) {
  // Three seconds in which every frame is 2 ms late: those sub-windows' minima sit 2 ms above
  // the line, and the fit leaves them out.
  MapperRun run(SyntheticMtiClock{});
  EXPECT_LT(run.steps(0, 20 * kPerSecond).max_error_ns, kBoundNs);
  EXPECT_LT(run.steps(20 * kPerSecond, 23 * kPerSecond, 2 * kNsPerMs).max_error_ns, kBoundNs);
  EXPECT_LT(run.steps(23 * kPerSecond, 60 * kPerSecond).max_error_ns, kBoundNs);
  EXPECT_EQ(run.mapper().stats().restarts(), 0u);
}

TEST(ClockMapper, StallBacklogIsMappedThroughTheLine) {
  // The reader stalls for 300 ms; the 120 frames queued meanwhile arrive together. They are
  // far behind the line but brief, so no restart, and their mapped times stay right.
  MapperRun run(SyntheticMtiClock{});
  run.steps(0, 20 * kPerSecond);
  const std::int64_t k0 = 20 * kPerSecond;
  const TimeNs release = run.clock().earliest_arrival(k0 + 120);
  const std::uint64_t delayed_before = run.mapper().stats().delayed;
  TimeNs worst = 0;
  for (std::int64_t k = k0; k < k0 + 120; ++k) {
    const MapperRun::Step r = run.step(k, release - run.clock().earliest_arrival(k));
    worst = std::max(worst, std::abs(r.error_ns));
  }
  EXPECT_LT(worst, kBoundNs);
  EXPECT_GE(run.mapper().stats().delayed - delayed_before, 110u);
  EXPECT_LT(run.steps(k0 + 120, 40 * kPerSecond).max_error_ns, kBoundNs);
  EXPECT_EQ(run.mapper().stats().restarts(), 0u);
}

TEST(ClockMapper, SampleTimeWrapsAt32Bits) {
  // 10 s before the counter wraps (2^32 ticks of 100 us, ~5 days).
  SyntheticMtiClock clock;
  clock.tick_start = 0xFFFFFFFFu - 10 * 10'000 + 1;
  MapperRun run(clock);
  EXPECT_LT(run.steps(0, 8 * kPerSecond).max_error_ns, kBoundNs);
  EXPECT_GT(clock.ticks(8 * kPerSecond), clock.ticks(12 * kPerSecond));  // wraps in between
  EXPECT_LT(run.steps(8 * kPerSecond, 30 * kPerSecond).max_error_ns, kBoundNs);
  EXPECT_EQ(run.mapper().stats().restarts(), 0u);
}

TEST(ClockMapper, NarrowCounterWrapsEveryFewMilliseconds) {
  // The same code on another sensor's 16-bit microsecond counter: it wraps every 65.5 ms.
  SyntheticMtiClock clock;
  clock.tick_ns = 1'000;
  clock.period_ticks = 2'500;
  lrodom::drivers::ClockMapperConfig config;
  config.tick_ns = 1'000;
  config.counter_bits = 16;
  lrodom::drivers::ClockMapper mapper(config);
  DelayModel delays(clock);
  TimeNs worst = 0;
  for (std::int64_t k = 0; k < 60 * kPerSecond; ++k) {
    bool outlier = false;
    const TimeNs truth = clock.earliest_arrival(k);
    const lrodom::drivers::ClockMapping m =
        mapper.observe(clock.ticks(k) & 0xFFFF, truth + delays.next(outlier));
    if (mapper.fitted()) worst = std::max(worst, std::abs(m.host_ns - truth));
  }
  EXPECT_LT(worst, kBoundNs);
  EXPECT_EQ(mapper.stats().restarts(), 0u);
}

TEST(ClockMapper, LongGapIsNotAJump) {
  // 30 s without frames (bus unplugged), the sensor running on: the line extrapolates.
  MapperRun run(SyntheticMtiClock{});
  run.steps(0, 20 * kPerSecond);
  EXPECT_LT(run.steps(50 * kPerSecond, 80 * kPerSecond).max_error_ns, kBoundNs);
  EXPECT_EQ(run.mapper().stats().restarts(), 0u);
}

TEST(ClockMapper, SensorRestartStartsOver) {
  MapperRun run(SyntheticMtiClock{});
  run.steps(0, 20 * kPerSecond);
  // The sensor restarts: its counter begins again near 0 while the host clock runs on.
  SyntheticMtiClock& c = run.clock();
  const TimeNs now = c.earliest_arrival(20 * kPerSecond);
  c.host_start = now;
  c.tick_start = 7;
  const MapperRun::Step first = run.step(0);
  EXPECT_EQ(first.mapping.status, lrodom::drivers::ClockStatus::kRestarted);
  EXPECT_EQ(first.mapping.host_ns, first.receive_ns);
  EXPECT_EQ(run.mapper().stats().jumps_backward, 1u);
  EXPECT_FALSE(run.mapper().fitted());
  EXPECT_LT(run.steps(1, 30 * kPerSecond).max_error_ns, kBoundNs);
  EXPECT_EQ(run.mapper().stats().restarts(), 1u);
}

TEST(ClockMapper, CounterStepForwardRestartsAtOnce) {
  // The counter leaps 1000 s ahead while the host moves 2.5 ms: a frame cannot come 1000 s
  // before it was sent.
  lrodom::drivers::ClockMapper m(mti_config());
  m.observe(1'000, kNsPerSec);
  const lrodom::drivers::ClockMapping r = m.observe(1'000 + 10'000'000, kNsPerSec + 2'500'000);
  EXPECT_EQ(r.status, lrodom::drivers::ClockStatus::kRestarted);
  EXPECT_EQ(r.host_ns, kNsPerSec + 2'500'000);
  EXPECT_EQ(m.stats().jumps_early, 1u);
}

TEST(ClockMapper, HostClockStepForwardRestartsAfterConfirmation) {
  // The host clock steps 10 s forward: every frame now looks 10 s late. For jump_confirm_ns
  // (1 s) the line still maps them; then the mapper restarts on the new host time.
  MapperRun run(SyntheticMtiClock{});
  run.steps(0, 20 * kPerSecond);
  const TimeNs step = 10 * kNsPerSec;
  std::int64_t k = 20 * kPerSecond;
  for (; k < 22 * kPerSecond; ++k) {
    const MapperRun::Step r = run.step(k, step);
    if (r.mapping.status == lrodom::drivers::ClockStatus::kRestarted) break;
    EXPECT_LT(std::abs(r.error_ns), kBoundNs);
    EXPECT_EQ(r.mapping.status, lrodom::drivers::ClockStatus::kDelayed);
  }
  EXPECT_EQ(run.mapper().stats().jumps_late, 1u);
  // Restarted one second of frames after the step.
  EXPECT_NEAR(static_cast<double>(k - 20 * kPerSecond), static_cast<double>(kPerSecond), 2.0);
  run.clock().host_start += step;
  EXPECT_LT(run.steps(k + 1, 40 * kPerSecond).max_error_ns, kBoundNs);
  EXPECT_EQ(run.mapper().stats().restarts(), 1u);
}

TEST(ClockMapper, RejectsBadConfiguration) {
  auto with = [](auto edit) {
    lrodom::drivers::ClockMapperConfig c = mti_config();
    edit(c);
    return c;
  };
  EXPECT_NO_THROW(lrodom::drivers::ClockMapper(with([](auto&) {})));
  EXPECT_THROW(lrodom::drivers::ClockMapper(with([](auto& c) { c.tick_ns = 0; })), std::invalid_argument);
  EXPECT_THROW(lrodom::drivers::ClockMapper(with([](auto& c) { c.counter_bits = 65; })), std::invalid_argument);
  EXPECT_THROW(lrodom::drivers::ClockMapper(with([](auto& c) { c.bucket_count = 2; })), std::invalid_argument);
  EXPECT_THROW(lrodom::drivers::ClockMapper(with([](auto& c) { c.bucket_count = 65; })), std::invalid_argument);
  EXPECT_THROW(lrodom::drivers::ClockMapper(with([](auto& c) { c.bucket_ns = -1; })), std::invalid_argument);
  EXPECT_THROW(lrodom::drivers::ClockMapper(with([](auto& c) { c.jump_threshold_ns = c.delayed_threshold_ns; })),
               std::invalid_argument);
  try {
    lrodom::drivers::ClockMapper(with([](auto& c) { c.counter_bits = 4; }));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "clock.counter_bits: 4 is not allowed (8..64)");
  }
}

}  // namespace
