// The CAN driver thread over both kinds of source: a candump log replayed (with back-pressure and
// with pacing), and kernel-layout frames through a socketpair as a SocketCAN socket would give.

#include <gtest/gtest.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "drivers/io/can_driver_thread.hpp"
#include "test/drivers/io/can_test_streams.hpp"
#include "test/support/wait_for.hpp"

namespace lrodom::drivers::io {
namespace {

CanDriverConfig one_bus() {
  CanDriverConfig c;
  CanBusConfig bus;
  bus.radar = smartmicro::RadarCycleConfig{};
  bus.imu = xsens::ImuSampleAssemblerConfig{};
  c.buses.push_back(bus);
  c.poll_timeout_ms = 20;
  return c;
}

std::string write_log(const test::MixedBus& stream, const char* name) {
  const auto path = std::filesystem::temp_directory_path() /
                    (std::string(name) + "-" + std::to_string(::getpid()) + ".log");
  std::ofstream out(path);
  out << "# a comment line, skipped\n";
  for (const auto& f : stream.frames) out << test::candump_line(f);
  return path.string();
}

std::unique_ptr<CanFrameSource> replay(const std::string& path, double speed) {
  const capture::CandumpBus buses[] = {{"can0", 0}};
  std::string error;
  auto reader = capture::CandumpReader::open(path, buses, error);
  EXPECT_NE(reader, nullptr) << error;
  return std::make_unique<CandumpFrameSource>(std::move(reader), speed);
}

TEST(CanDriverThread, ReplayWithBackPressureLosesNothing) {
  const test::MixedBus stream = test::mixed_bus(20);
  const std::string log = write_log(stream, "lrodom-can-replay");
  RadarScanRing radar(2);  // tiny rings: the consumer below is slow on purpose
  ImuSampleRing imu(4);
  CanDriverConfig config = one_bus();
  config.wait_when_full = true;
  CanDriverThread driver(config, replay(log, 0.0), radar, imu);
  driver.start();
  int scans = 0;
  int samples = 0;
  std::uint32_t expected_cycle = 0;
  ASSERT_TRUE(test::wait_for([&] {
    core::RadarScan s;
    while (radar.try_pop(s)) {
      EXPECT_EQ(s.cycle_count, expected_cycle++);
      EXPECT_EQ(s.count, 5);
      ++scans;
    }
    core::ImuSample m;
    if (imu.try_pop(m)) ++samples;  // one per turn: slower than the producer
    return driver.stats().finished && scans == stream.radar_cycles &&
           samples == stream.imu_groups;
  }));
  driver.stop();
  const CanDriverStats s = driver.stats();
  EXPECT_TRUE(s.stopped);  // the final publication, which a polling reader cannot make it lose
  EXPECT_EQ(s.radar_scans, 20u);
  EXPECT_EQ(s.radar_scans_dropped, 0u);
  EXPECT_EQ(s.imu_samples, 200u);
  EXPECT_EQ(s.imu_samples_dropped, 0u);
  EXPECT_EQ(s.frames, stream.frames.size());
  ASSERT_TRUE(s.source.replay.has_value());
  EXPECT_EQ(s.source.replay->comments, 1u);
  EXPECT_FALSE(s.source.replay_failed);
  EXPECT_EQ(s.buses[0].dispatch.unclaimed_frames, 20u);
  std::filesystem::remove(log);
}

TEST(CanDriverThread, WatermarksFollowTheLogAndRefuseWhatComesBehindThem) {
  // 10 cycles, then the log's clock steps back 10 s for 4 more: those 4 cycles (and their IMU
  // samples) are behind what the watermarks already promised, so they must not be handed on.
  test::MixedBus stream = test::mixed_bus(10);
  const test::MixedBus behind =
      test::mixed_bus(4, 1'800'000'000LL * core::kNsPerSec - 10 * core::kNsPerSec);
  stream.frames.insert(stream.frames.end(), behind.frames.begin(), behind.frames.end());
  const std::string log = write_log(stream, "lrodom-can-watermark");
  RadarScanRing radar(32);
  ImuSampleRing imu(256);
  core::StreamWatermark radar_watermark;
  core::StreamWatermark imu_watermark;
  CanDriverConfig config = one_bus();
  config.wait_when_full = true;
  CanDriverThread driver(config, replay(log, 0.0), radar, imu,
                         {&radar_watermark, &imu_watermark});
  driver.start();
  ASSERT_TRUE(test::wait_for([&] { return driver.stats().finished; }));
  driver.stop();
  const CanDriverStats s = driver.stats();
  EXPECT_EQ(s.radar_scans, 10u);
  EXPECT_EQ(s.radar_scans_late, 4u);
  EXPECT_EQ(s.imu_samples, 100u);
  EXPECT_EQ(s.imu_samples_late, 40u);
  EXPECT_EQ(radar_watermark.watermark(), core::kStreamFinished);
  EXPECT_EQ(imu_watermark.watermark(), core::kStreamFinished);
  core::TimeNs last = 0;
  core::RadarScan r;
  while (radar.try_pop(r)) {
    EXPECT_GT(r.time_ns, last);
    last = r.time_ns;
  }
  std::filesystem::remove(log);
}

// Hands over one frame per read, so a test sees the watermarks after each frame.
class OneFrameAtATime final : public CanFrameSource {
 public:
  explicit OneFrameAtATime(std::vector<can::CanFrame> frames) : frames_(std::move(frames)) {}
  CanSourceRead read(std::span<can::CanFrame> out, int) noexcept override {
    if (next_ == frames_.size()) return {CanSourceStatus::kEnd, 0, 0};
    out[0] = frames_[next_++];
    return {CanSourceStatus::kFrames, 1, 0};
  }
  void copy_counters(CanSourceCounters&) const noexcept override {}

 private:
  std::vector<can::CanFrame> frames_;
  std::size_t next_ = 0;
};

// A cycle's header comes the radar's latency after its measurement, so with no cycle being
// received the radar is complete up to the bus time less that latency; a cycle being received
// holds the watermark below its own time until it is complete; one left open longer than the
// look-ahead holds it no longer.
TEST(CanDriverThread, AnOpenRadarCycleHoldsTheRadarWatermarkAtItsTime) {
  constexpr core::TimeNs kMs = core::kNsPerMs;
  constexpr core::TimeNs t0 = 1'800'000'000LL * core::kNsPerSec;
  constexpr core::TimeNs kLatency = 5 * kMs;
  std::vector<can::CanFrame> frames;
  const auto other_node = [&](core::TimeNs t) {
    frames.push_back(test::smartmicro::classic_frame(0x123, {1, 2, 3, 4, 5, 6, 7, 8}, t));
  };
  other_node(t0 + 90 * kMs);
  std::vector<test::smartmicro::Target> targets(3);
  for (std::size_t i = 0; i < targets.size(); ++i) targets[i].range_m = 10.0 + static_cast<double>(i);
  // Header frames at 100, 101, 102 ms, then the targets' two frames each, 1 ms apart: done at 108.
  const auto cycle =
      test::smartmicro::cycle_frames(0x400, {}, targets, t0 + 100 * kMs, 1 * kMs);
  ASSERT_EQ(cycle.size(), 9u);
  frames.insert(frames.end(), cycle.begin(), cycle.end());
  other_node(t0 + 130 * kMs);
  // A second cycle cut short: its header, then nothing of it for longer than the look-ahead.
  const auto cut = test::smartmicro::cycle_frames(0x400, {}, targets, t0 + 200 * kMs, 1 * kMs);
  frames.insert(frames.end(), cut.begin(), cut.begin() + 3);
  other_node(t0 + 250 * kMs);
  other_node(t0 + 280 * kMs);

  CanDriverConfig config = one_bus();
  config.buses[0].radar->latency_ns = kLatency;
  RadarScanRing radar(8);
  ImuSampleRing imu(8);
  core::StreamWatermark radar_watermark, imu_watermark;
  CanDriverThread driver(config, std::make_unique<OneFrameAtATime>(frames), radar, imu,
                         {&radar_watermark, &imu_watermark});
  std::vector<core::TimeNs> after;  // the radar watermark after each frame, from t0
  while (driver.step(0)) after.push_back(radar_watermark.watermark() - t0);
  ASSERT_EQ(after.size(), frames.size());
  EXPECT_EQ(after[0], 85 * kMs);      // nothing open: 90 ms less the latency
  EXPECT_EQ(after[1], 95 * kMs - 1);  // the header at 100: a cycle measured at 95 is coming
  EXPECT_EQ(after[8], 95 * kMs - 1);  // still open at 107, one frame short
  EXPECT_EQ(after[9], 103 * kMs);     // complete at 108: the bus less the latency again
  EXPECT_EQ(after[10], 125 * kMs);    // 130 less the latency
  EXPECT_EQ(after[11], 195 * kMs - 1);  // the cut cycle's header at 200
  EXPECT_EQ(after[14], 195 * kMs - 1);  // 250: open 50 ms, within the 60 ms look-ahead
  EXPECT_EQ(after[15], 220 * kMs);      // 280: past it, the look-ahead's bound
  std::size_t cycles = 0;
  for (; radar.try_front() != nullptr; radar.release()) ++cycles;
  EXPECT_EQ(cycles, 1u);
}

TEST(CanDriverThread, LiveFullRingsDropTheNewestAndCountThem) {
  const test::MixedBus stream = test::mixed_bus(10);
  const std::string log = write_log(stream, "lrodom-can-drop");
  RadarScanRing radar(2);
  ImuSampleRing imu(8);
  CanDriverThread driver(one_bus(), replay(log, 0.0), radar, imu);  // nobody consumes
  driver.start();
  ASSERT_TRUE(test::wait_for([&] { return driver.stats().finished; }));
  driver.stop();
  const CanDriverStats s = driver.stats();
  EXPECT_EQ(s.radar_scans, 2u);
  EXPECT_EQ(s.radar_scans_dropped, 8u);
  EXPECT_EQ(s.imu_samples, 8u);
  EXPECT_EQ(s.imu_samples_dropped, 92u);
  core::RadarScan first;
  ASSERT_TRUE(radar.try_pop(first));
  EXPECT_EQ(first.cycle_count, 0u);  // the oldest are kept
  std::filesystem::remove(log);
}

TEST(CanDriverThread, PacedReplayTakesAsLongAsTheRecording) {
  const test::MixedBus stream = test::mixed_bus(6);  // 0.3 s of bus
  const std::string log = write_log(stream, "lrodom-can-paced");
  RadarScanRing radar(16);
  ImuSampleRing imu(128);
  const auto start = std::chrono::steady_clock::now();
  CanDriverThread driver(one_bus(), replay(log, 1.0), radar, imu);
  driver.start();
  ASSERT_TRUE(test::wait_for([&] { return driver.stats().finished; }));
  const auto elapsed = std::chrono::steady_clock::now() - start;
  driver.stop();
  // The last frame was logged 0.297 s after the first; pacing may only be late, never early,
  // and not ten times late even on a loaded machine.
  EXPECT_GE(elapsed, std::chrono::milliseconds(290));
  EXPECT_LT(elapsed, std::chrono::seconds(3));
  EXPECT_EQ(driver.stats().radar_scans, 6u);
  std::filesystem::remove(log);
}

// Kernel layout (linux/can.h), written field by field: a classic frame is 16 bytes.
std::array<std::uint8_t, 16> kernel_frame(const can::CanFrame& f) {
  std::array<std::uint8_t, 16> raw{};
  const std::uint32_t id = f.id;  // standard ids: no flag bits
  std::memcpy(raw.data(), &id, 4);  // host byte order, as the kernel writes it
  raw[4] = f.len;
  std::memcpy(raw.data() + 8, f.data.data(), f.len);
  return raw;
}

// Reads as a live source of two buses hands them over: each read the frames given for it, and
// which buses had nothing more waiting.
class ScriptedBuses final : public CanFrameSource {
 public:
  struct Read {
    std::vector<can::CanFrame> frames;  // at most kMaxCanBatch
    std::uint8_t drained = 0;
  };
  explicit ScriptedBuses(std::vector<Read> reads) : reads_(std::move(reads)) {}
  CanSourceRead read(std::span<can::CanFrame> out, int) noexcept override {
    if (next_ == reads_.size()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return {CanSourceStatus::kIdle, 0, 0};
    }
    const Read& r = reads_[next_++];
    std::copy(r.frames.begin(), r.frames.end(), out.begin());
    return {CanSourceStatus::kFrames, static_cast<int>(r.frames.size()), r.drained};
  }
  void copy_counters(CanSourceCounters&) const noexcept override {}
  bool done() const { return next_ == reads_.size(); }

 private:
  std::vector<Read> reads_;
  std::atomic<std::size_t> next_{0};
};

// Live with the radar on bus 0 and the IMU on bus 1, both with 100 ms queued (a thread started
// late, a descheduled one): bus 0 is read first to its end. Its frames must not carry the IMU's
// watermark past the samples still queued on bus 1.
TEST(CanDriverThread, LiveBusesReadOneAfterTheOtherRefuseNothing) {
  const core::TimeNs start = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::system_clock::now().time_since_epoch())
                                 .count() -
                             core::kNsPerSec;
  const test::MixedBus stream = test::mixed_bus(2, start);
  std::vector<can::CanFrame> radar_frames, imu_frames;
  for (can::CanFrame f : stream.frames) {
    if (f.id >= 0x400) {
      f.bus = 0;
      radar_frames.push_back(f);
    } else if (f.id != 0x123) {
      f.bus = 1;
      imu_frames.push_back(f);
    }
  }
  ASSERT_LE(radar_frames.size(), kMaxCanBatch);
  const std::size_t half = imu_frames.size() / 2;
  std::vector<ScriptedBuses::Read> reads;
  reads.push_back({radar_frames, 0b01});  // bus 0 read to its end; bus 1 not read yet
  reads.push_back({{imu_frames.begin(), imu_frames.begin() + static_cast<long>(half)}, 0});
  reads.push_back({{imu_frames.begin() + static_cast<long>(half), imu_frames.end()}, 0b11});
  for (const auto& r : reads) ASSERT_LE(r.frames.size(), kMaxCanBatch);

  CanDriverConfig config;
  CanBusConfig radar_bus, imu_bus;
  radar_bus.bus = 0;
  radar_bus.radar = smartmicro::RadarCycleConfig{};
  imu_bus.bus = 1;
  imu_bus.imu = xsens::ImuSampleAssemblerConfig{};
  config.buses = {radar_bus, imu_bus};
  config.watermarks_follow_clock = true;
  core::StreamWatermark radar_watermark, imu_watermark;
  RadarScanRing radar(8);
  ImuSampleRing imu(64);
  auto source = std::make_unique<ScriptedBuses>(std::move(reads));
  const ScriptedBuses& script = *source;
  CanDriverThread driver(config, std::move(source), radar, imu, {&radar_watermark, &imu_watermark});
  driver.start();
  ASSERT_TRUE(test::wait_for([&] { return script.done(); }));
  driver.stop();
  const CanDriverStats s = driver.stats();
  EXPECT_EQ(s.radar_scans, 2u);
  EXPECT_EQ(s.imu_samples, static_cast<std::uint64_t>(stream.imu_groups));
  EXPECT_EQ(s.radar_scans_late, 0u);
  EXPECT_EQ(s.imu_samples_late, 0u);
  // Both buses drained at the end: their watermarks follow the clock, past every item.
  EXPECT_GT(imu_watermark.watermark(), start + 100 * core::kNsPerMs);
  EXPECT_GT(radar_watermark.watermark(), start + 100 * core::kNsPerMs);
}

TEST(CanDriverThread, SocketCanReadPathThroughASocketpair) {
  static_assert(sizeof(can_frame) == 16);
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds), 0);
  SocketCanSourceConfig source_config;
  source_config.interface_name = "test0";
  SocketCanSource source(fds[0], source_config);
  RadarScanRing radar(8);
  ImuSampleRing imu(64);
  CanDriverThread driver(one_bus(), std::make_unique<SocketCanFrameSource>(std::move(source)),
                         radar, imu);
  driver.start();
  const test::MixedBus stream = test::mixed_bus(3);
  for (const auto& f : stream.frames) {
    const auto raw = kernel_frame(f);
    ASSERT_EQ(::send(fds[1], raw.data(), raw.size(), 0), static_cast<ssize_t>(raw.size()));
  }
  ASSERT_TRUE(test::wait_for([&] { return driver.stats().radar_scans == 3; }));
  driver.stop();
  ::close(fds[1]);
  const CanDriverStats s = driver.stats();
  ASSERT_TRUE(s.source.sockets[0].has_value());
  EXPECT_EQ(s.source.sockets[0]->frames, stream.frames.size());
  EXPECT_EQ(s.frames, stream.frames.size());
  core::RadarScan scan;
  ASSERT_TRUE(radar.try_pop(scan));
  EXPECT_EQ(scan.count, 5);
  EXPECT_NEAR(scan.points[4].range_m, 14.0, 0.02);
}

TEST(CanDriverThread, BadReplaySpeedIsRefused) {
  const std::string log = write_log(test::mixed_bus(1), "lrodom-can-speed");
  for (double speed : {-1.0, 0.001, 1e6, std::nan("")}) {
    EXPECT_THROW(replay(log, speed), std::invalid_argument) << speed;
  }
  std::filesystem::remove(log);
}

TEST(CanDriverThread, BadConfigurationIsRefused) {
  RadarScanRing radar(2);
  ImuSampleRing imu(2);
  CanDriverConfig twice = one_bus();
  twice.buses.push_back(twice.buses.front());
  EXPECT_THROW(CanDriverThread(twice, nullptr, radar, imu), std::invalid_argument);
  CanDriverConfig none;
  EXPECT_THROW(CanDriverThread(none, nullptr, radar, imu), std::invalid_argument);
  // The radar's watermark follows one radar's open cycle: a second radar is refused.
  CanDriverConfig two_radars = one_bus();
  two_radars.buses.push_back(two_radars.buses.front());
  two_radars.buses.back().bus = 1;
  try {
    CanDriverThread(two_radars, nullptr, radar, imu);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "can: a radar on bus 0 and another on bus 1");
  }
}

}  // namespace
}  // namespace lrodom::drivers::io
