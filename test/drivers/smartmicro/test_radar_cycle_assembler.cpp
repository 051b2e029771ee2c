// Cycle assembly when all goes well, and which frames the assembler takes as its own.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "test/drivers/smartmicro/assembler_test_support.hpp"

namespace lrodom::test::smartmicro {
namespace {

constexpr double deg(double d) { return d * std::numbers::pi / 180.0; }

// The golden header announces 17 targets; each is sent as the golden part A and B.
std::vector<CanFrame> golden_cycle() {
  const Payload mux0{0x5B, 0x83, 0x82, 0x32, 0x3B, 0x80, 0x88, 0x0C};
  const Payload mux1{0x89, 0x83, 0x06, 0x00, 0x00, 0x00, 0x00, 0x40};
  const Payload mux2{0x6A, 0x7C, 0x26, 0xA3, 0x00, 0x00, 0x00, 0x80};
  const Payload a{0x62, 0xC1, 0x40, 0x55, 0x03, 0xD8, 0x0D, 0x00};
  const Payload b{0x6D, 0x0A, 0x7D, 0x01, 0x60, 0xCB, 0x01, 0x00};
  std::vector<CanFrame> frames{classic_frame(kBase, mux0, kStart),
                               classic_frame(kBase, mux1, kStart + 1000),
                               classic_frame(kBase, mux2, kStart + 2000)};
  for (std::uint32_t i = 0; i < 17; ++i) {
    frames.push_back(classic_frame(kBase + 1 + i, a, kStart + 3000 + 2000 * i));
    frames.push_back(classic_frame(kBase + 1 + i, b, kStart + 4000 + 2000 * i));
  }
  return frames;
}

TEST(SmartmicroAssembler, GoldenCycleCompletesOnLastPartB) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  const std::vector<CanFrame> frames = golden_cycle();
  const std::vector<FrameResult> results = feed(assembler, frames);
  for (std::size_t i = 0; i + 1 < results.size(); ++i) EXPECT_EQ(results[i], kConsumed) << i;
  EXPECT_EQ(results.back(), kComplete);

  const core::RadarScan& scan = assembler.completed();
  EXPECT_EQ(scan.time_ns, kStart);
  EXPECT_EQ(scan.cycle_count, 7759109U);
  EXPECT_FLOAT_EQ(scan.cycle_duration_s, 54.976e-3F);
  EXPECT_EQ(scan.announced_targets, 17);
  ASSERT_EQ(scan.count, 17);
  for (std::size_t i = 0; i < scan.count; ++i) {
    // Hand-computed in test_target_point.cpp (GoldenTarget).
    EXPECT_NEAR(scan.points[i].x, 6.2841, 1e-4);
    EXPECT_NEAR(scan.points[i].y, -3.2296, 1e-4);
    EXPECT_NEAR(scan.points[i].z, 0.4544, 1e-4);
    EXPECT_NEAR(scan.points[i].azimuth_rad, deg(-27.2), 1e-6);
    EXPECT_EQ(scan.points[i].snr_db, 38.0F);
  }
  EXPECT_EQ(assembler.stats().cycles_complete, 1U);
  EXPECT_EQ(assembler.stats().targets, 17U);
  EXPECT_EQ(assembler.stats().frames_consumed, 37U);
  EXPECT_EQ(assembler.stats().dropped.total(), 0U);
}

TEST(SmartmicroAssembler, CompletedHeaderKeepsSensorModeAndRawMux1And2) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  feed(assembler, golden_cycle());
  const auto& header = assembler.completed_header();
  EXPECT_EQ(header.cycle.frequency_sweep, 3);
  EXPECT_EQ(header.cycle.target_count, 17);
  EXPECT_EQ(header.mux1_word, 0x4000'0000'0006'8389ULL);
  EXPECT_EQ(header.mux2_word, 0x8000'0000'A326'7C6AULL);
}

TEST(SmartmicroAssembler, ZeroTargetCycleCompletesAtMux2) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  EXPECT_EQ(feed(assembler, cycle(0)), (std::vector{kConsumed, kConsumed, kComplete}));
  EXPECT_EQ(assembler.completed().count, 0);
  EXPECT_EQ(assembler.completed().announced_targets, 0);
  // A target frame after it is not part of any cycle.
  EXPECT_EQ(assembler.add_frame(classic_frame(kBase + 1, target_part_a({}), kStart)), kIgnored);
}

TEST(SmartmicroAssembler, TargetsKeepTheirOrderAndValues) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  std::vector<Target> targets(3);
  targets[0] = {.range_m = 12.0,
                .azimuth_deg = 8.0,
                .elevation_deg = 0.0,
                .radial_speed_mps = -4.0,
                .rcs_dbsm = 10.0,
                .power_db = 90.0,
                .noise_db = 30.0};
  targets[1] = {.range_m = 30.0,
                .azimuth_deg = 0.0,
                .elevation_deg = 2.0,
                .radial_speed_mps = 1.2,
                .rcs_dbsm = -5.0,
                .power_db = 70.0,
                .noise_db = 35.5};
  targets[2] = {.range_m = 4.0};
  feed(assembler, cycle_frames(kBase, CycleInfo{.cycle_count = 42}, targets, kStart));
  const core::RadarScan& scan = assembler.completed();
  ASSERT_EQ(scan.count, 3);
  EXPECT_EQ(scan.cycle_count, 42U);
  EXPECT_NEAR(scan.points[0].range_m, 12.0, 1e-5);
  EXPECT_NEAR(scan.points[0].azimuth_rad, deg(8.0), 1e-6);
  EXPECT_NEAR(scan.points[0].radial_speed_mps, -4.0, 1e-5);
  EXPECT_NEAR(scan.points[0].rcs_dbsm, 10.0, 1e-5);
  EXPECT_NEAR(scan.points[0].snr_db, 60.0, 1e-5);
  // 30 m at elevation 2 deg: z = 30 sin 2 deg = 30 * 0.034899 = 1.0470.
  EXPECT_NEAR(scan.points[1].z, 1.0470, 1e-4);
  EXPECT_NEAR(scan.points[1].radial_speed_mps, 1.2, 1e-5);
  EXPECT_NEAR(scan.points[1].snr_db, 34.5, 1e-5);
  EXPECT_NEAR(scan.points[2].x, 4.0, 1e-5);
}

TEST(SmartmicroAssembler, FullTargetListOf255) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  const std::vector<FrameResult> results = feed(assembler, cycle(255));
  EXPECT_EQ(results.size(), 3U + 510U);
  EXPECT_EQ(results.back(), kComplete);
  ASSERT_EQ(assembler.completed().count, 255);
  EXPECT_NEAR(assembler.completed().points[254].range_m, 255.0, 1e-4);
}

TEST(SmartmicroAssembler, ConsecutiveCycles) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  for (int n = 0; n < 5; ++n) {
    const auto frames = cycle(static_cast<std::size_t>(n), kStart + n * 55 * core::kNsPerMs);
    EXPECT_EQ(feed(assembler, frames).back(), kComplete) << n;
    EXPECT_EQ(assembler.completed().count, n);
    EXPECT_EQ(assembler.completed().time_ns, kStart + n * 55 * core::kNsPerMs);
  }
  EXPECT_EQ(assembler.stats().cycles_complete, 5U);
  EXPECT_EQ(assembler.stats().targets, 0U + 1 + 2 + 3 + 4);
}

// The receive time of mux 0 minus the configured latency; later frames' times do not matter.
TEST(SmartmicroAssembler, TimeIsMux0ReceiveMinusLatency) {
  RadarCycleConfig config;
  config.latency_ns = 25 * core::kNsPerMs;
  RadarCycleAssembler assembler(config);
  const auto frames =
      cycle_frames(kBase, CycleInfo{}, numbered_targets(4), kStart, 3 * core::kNsPerMs);
  feed(assembler, frames);
  EXPECT_EQ(assembler.completed().time_ns, kStart - 25 * core::kNsPerMs);
}

// Results stay readable while the next cycle arrives, up to its completion.
TEST(SmartmicroAssembler, CompletedScanUntouchedByTheNextCycle) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  feed(assembler, cycle(2, kStart));
  auto next = cycle(3, kStart + core::kNsPerSec);
  const CanFrame last = next.back();
  next.pop_back();
  feed(assembler, next);
  EXPECT_EQ(assembler.completed().count, 2);
  EXPECT_EQ(assembler.completed().time_ns, kStart);
  EXPECT_NEAR(assembler.completed().points[1].range_m, 2.0, 1e-5);
  EXPECT_EQ(assembler.add_frame(last), kComplete);
  EXPECT_EQ(assembler.completed().count, 3);
  EXPECT_EQ(assembler.completed().time_ns, kStart + core::kNsPerSec);
}

TEST(SmartmicroAssembler, V8LayoutAndFlippedAzimuthFromConfig) {
  RadarCycleConfig config;
  config.layout = TargetLayout::kV8;
  config.flip_azimuth = true;
  RadarCycleAssembler assembler(config);
  // Part A: range raw 500 (20 m) -> bits 1..13 = 0x3E8 in bytes 0..1; azimuth raw 761 (+40 deg)
  // -> bits 22..31, the bytes 2..3 word 761 << 6 = 0xBE40; V8 speed raw 3846 (-10 m/s) in bytes
  // 4..6 as in the decoder's SpeedLayoutsHandComputed.
  const Payload a{0xE8, 0x03, 0x40, 0xBE, 0x00, 0x83, 0x07, 0x00};
  const Payload b{0x01, 0, 0, 0, 0x00, 0x3F, 0, 0};  // part B, elevation raw 504 (-0.28 deg)
  std::vector<CanFrame> frames = cycle_frames(kBase, CycleInfo{}, {}, kStart);
  frames.front() = classic_frame(kBase, header_mux0(CycleInfo{.target_count = 1}), kStart);
  frames.push_back(classic_frame(kBase + 1, a, kStart));
  frames.push_back(classic_frame(kBase + 1, b, kStart));
  EXPECT_EQ(feed(assembler, frames).back(), kComplete);
  const core::RadarPoint& p = assembler.completed().points[0];
  EXPECT_NEAR(p.range_m, 20.0, 1e-5);
  EXPECT_NEAR(p.radial_speed_mps, -10.0, 1e-5);
  EXPECT_NEAR(p.azimuth_rad, deg(-40.0), 1e-6);
  EXPECT_NEAR(p.elevation_rad, deg(-0.28), 1e-6);
  EXPECT_LT(p.y, 0.0F);  // the sensor said left; the flip puts it right
}

TEST(SmartmicroAssembler, ClaimsBaseToBasePlus255) {
  RadarCycleConfig config;
  config.base_id = 0x500;
  RadarCycleAssembler assembler(config);
  EXPECT_FALSE(assembler.claims(0x4FF));
  EXPECT_TRUE(assembler.claims(0x500));
  EXPECT_TRUE(assembler.claims(0x5FF));
  EXPECT_FALSE(assembler.claims(0x600));
  EXPECT_FALSE(assembler.claims(0));
}

TEST(SmartmicroAssembler, OtherIdsAreNotMine) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  for (std::uint32_t id : {kBase - 1, kBase + 256, 0x123U, 0x7FFU}) {
    EXPECT_EQ(assembler.add_frame(classic_frame(id, header_mux0({}), kStart)), kNotMine) << id;
  }
  EXPECT_EQ(assembler.stats().frames_consumed + assembler.stats().frames_skipped, 0U);
}

// A 29-bit id 0x400 is another node's, so neither it nor a "target" with an extended id joins
// the cycle, which still completes.
TEST(SmartmicroAssembler, ExtendedIdsWithOurNumbersAreNotMine) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  auto frames = cycle(1);
  CanFrame ext_header = frames[0];
  ext_header.flags = drivers::can::kExtendedId;
  CanFrame ext_target = frames[3];
  ext_target.flags = drivers::can::kExtendedId;
  EXPECT_EQ(assembler.add_frame(ext_header), kNotMine);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i == 3) {
      EXPECT_EQ(assembler.add_frame(ext_target), kNotMine);
    }
    if (i + 1 < frames.size()) {
      EXPECT_EQ(assembler.add_frame(frames[i]), kConsumed);
    }
  }
  EXPECT_EQ(assembler.add_frame(frames.back()), kComplete);
}

TEST(SmartmicroAssembler, ErrorFramesAreNotMine) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  CanFrame error = classic_frame(kBase, header_mux0({}), kStart);
  error.flags = drivers::can::kError;
  EXPECT_EQ(assembler.add_frame(error), kNotMine);
  EXPECT_EQ(assembler.stats().frames_consumed, 0U);
}

// Remote requests and CAN FD frames on our ids are counted and otherwise leave the cycle alone.
TEST(SmartmicroAssembler, RemoteAndFdFramesAreIgnoredAndCounted) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  auto frames = cycle(2);
  CanFrame remote = classic_frame(kBase + 1, {}, kStart);
  remote.flags = drivers::can::kRemote;
  remote.len = 0;
  CanFrame fd = frames[4];
  fd.flags = drivers::can::kFd;
  for (std::size_t i = 0; i + 1 < frames.size(); ++i) {
    EXPECT_EQ(assembler.add_frame(frames[i]), kConsumed);
    EXPECT_EQ(assembler.add_frame(remote), kIgnored);
    EXPECT_EQ(assembler.add_frame(fd), kIgnored);
  }
  EXPECT_EQ(assembler.add_frame(frames.back()), kComplete);
  EXPECT_EQ(assembler.stats().remote_frames, 6U);
  EXPECT_EQ(assembler.stats().fd_frames, 6U);
  EXPECT_EQ(assembler.stats().dropped.total(), 0U);
}

TEST(SmartmicroAssembler, BusFilter) {
  RadarCycleConfig config;
  config.bus = 1;
  RadarCycleAssembler assembler(config);
  auto frames = cycle(1);
  for (CanFrame f : frames) {
    f.bus = 0;
    EXPECT_EQ(assembler.add_frame(f), kNotMine);
  }
  for (CanFrame& f : frames) f.bus = 1;
  EXPECT_EQ(feed(assembler, frames).back(), kComplete);
}

TEST(SmartmicroAssembler, AnyBusWithoutFilter) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  auto frames = cycle(1);
  for (CanFrame& f : frames) f.bus = 3;
  EXPECT_EQ(feed(assembler, frames).back(), kComplete);
}

TEST(SmartmicroAssembler, RejectsBadConfig) {
  RadarCycleConfig config;
  config.base_id = 0x700;  // targets up to 0x7FF: the highest base that fits
  EXPECT_NO_THROW(RadarCycleAssembler{config});
  config.base_id = 0x701;
  EXPECT_THROW(RadarCycleAssembler{config}, std::invalid_argument);
  config = {};
  config.latency_ns = -1;
  EXPECT_THROW(RadarCycleAssembler{config}, std::invalid_argument);
}

TEST(SmartmicroAssembler, EmptyScanBeforeFirstCycle) {
  RadarCycleAssembler assembler(RadarCycleConfig{});
  EXPECT_EQ(assembler.completed().count, 0);
  EXPECT_EQ(assembler.completed().time_ns, 0);
}

}  // namespace
}  // namespace lrodom::test::smartmicro
