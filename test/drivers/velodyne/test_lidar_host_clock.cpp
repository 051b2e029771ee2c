// A free-running Velodyne clock (no PPS) onto the host base: a sensor 20 min ahead of the host
// and running 100 ppm fast, its packets received 150 us after their last firing with up to
// 80 us of jitter. Truth is the generator's: the true time of each revolution's first firing.
// Mapped, every scan starts within 0.4 ms of the truth over 20 s (the drift alone moves the raw
// times by 2 ms); used as is (a PPS-locked sensor) the times are the sensor's.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "drivers/velodyne/scan_assembler.hpp"
#include "test/drivers/velodyne/synthetic_packets.hpp"

namespace lrodom::drivers::velodyne {
namespace {

using core::TimeNs;

constexpr TimeNs kHourStart = 1'800'000'000LL * core::kNsPerSec;
constexpr double kAheadS = 1200.0;  // the sensor's clock against the host's
constexpr double kFast = 100e-6;    // and its rate

// True (host) time of a sensor-clock instant, both in ns since the epoch.
double true_of_sensor(double sensor_ns) {
  return static_cast<double>(kHourStart) +
         (sensor_ns - static_cast<double>(kHourStart) - kAheadS * 1e9) / (1.0 + kFast);
}

// Records each published scan's start and whether it was whole.
class StartsSink : public ScanSink {
 public:
  core::LidarScan* begin_scan() noexcept override { return &scan_; }
  void publish_scan() noexcept override {
    starts.push_back(scan_.start_ns);
    partial.push_back(scan_.partial);
  }
  std::vector<TimeNs> starts;
  std::vector<bool> partial;

 private:
  core::LidarScan scan_{60000};
};

// 20 s of a VLP-16 at 600 rpm from 90 deg; the sensor's clock says 20 min past the host's hour.
std::vector<TimeNs> scan_starts(bool map_to_host, ScanAssemblerStats* stats = nullptr) {
  test::Vlp16Stream stream;
  stream.start_us = static_cast<std::uint32_t>(kAheadS * 1e6) + 1'000'000;
  ScanAssemblerConfig config;
  if (map_to_host) config.host_clock = free_running_lidar_clock();
  StartsSink sink;
  ScanAssembler assembler(config, sink);
  const int packets = static_cast<int>(20e6 / test::Vlp16Stream::kPacketUs);
  std::uint64_t jitter_state = 12345;
  for (int n = 0; n < packets; ++n) {
    const double sensor_last_firing_ns =
        static_cast<double>(kHourStart) + (stream.start_us + (n + 1) * test::Vlp16Stream::kPacketUs) * 1e3;
    jitter_state = jitter_state * 6364136223846793005ULL + 1442695040888963407ULL;
    const double jitter_ns = static_cast<double>(jitter_state >> 40) / (1 << 24) * 80e3;
    const auto receive = static_cast<TimeNs>(true_of_sensor(sensor_last_firing_ns) + 150e3 + jitter_ns);
    EXPECT_EQ(assembler.add_packet(stream.packet(n), receive), PacketStatus::kOk);
  }
  if (stats != nullptr) *stats = assembler.stats();
  std::vector<TimeNs> whole;
  for (std::size_t i = 0; i < sink.starts.size(); ++i) {
    if (!sink.partial[i]) whole.push_back(sink.starts[i]);
  }
  return whole;
}

// The sensor-clock time of revolution k's first firing: the head, from 90 deg at the stream's
// start, passes 0 deg (k x 360 deg) then; the first firing comes within one 55.296 us sequence.
double sensor_start_of_revolution(int k) {
  const test::Vlp16Stream stream;
  const double us = (360.0 * k - 90.0) / stream.deg_per_us();
  return static_cast<double>(kHourStart) + (kAheadS * 1e6 + 1'000'000 + us) * 1e3;
}

TEST(LidarHostClock, AFreeRunningClockIsMappedOntoTheHostBaseOffsetAndDrift) {
  ScanAssemblerStats stats;
  const std::vector<TimeNs> starts = scan_starts(true, &stats);
  ASSERT_GE(starts.size(), 195u);
  double worst_after_fit_us = 0.0;
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const double truth = true_of_sensor(sensor_start_of_revolution(static_cast<int>(i) + 1));
    const double error_us = (static_cast<double>(starts[i]) - truth) / 1e3;
    // From the start the first packets' own delay is all: under 0.3 ms early...
    EXPECT_LT(std::abs(error_us), 400.0) << "scan " << i;
    // ...and once the fit has three 1 s windows, the jitter is gone.
    if (i >= 40) worst_after_fit_us = std::max(worst_after_fit_us, std::abs(error_us));
  }
  EXPECT_LT(worst_after_fit_us, 300.0);
  EXPECT_EQ(stats.host_clock.restarts(), 0u);
}

TEST(LidarHostClock, APpsLockedSensorsTimesAreUsedAsTheyAre) {
  const std::vector<TimeNs> starts = scan_starts(false);
  ASSERT_GE(starts.size(), 195u);
  for (std::size_t i = 0; i < starts.size(); i += 50) {
    const double sensor = sensor_start_of_revolution(static_cast<int>(i) + 1);
    EXPECT_NEAR(static_cast<double>(starts[i]), sensor, 60e3) << "scan " << i;
  }
}

}  // namespace
}  // namespace lrodom::drivers::velodyne
