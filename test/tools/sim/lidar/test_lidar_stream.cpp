#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "drivers/velodyne/scan_assembler.hpp"
#include "test/tools/sim/lidar/lidar_test_support.hpp"

namespace lrodom::sim {
namespace {

using namespace test;  // NOLINT: the shared helpers of these tests
namespace vd = drivers::velodyne;

class SizeSink : public vd::ScanSink {
 public:
  SizeSink() : scan_(40'000) {}
  core::LidarScan* begin_scan() noexcept override { return &scan_; }
  void publish_scan() noexcept override { scans.push_back({scan_.size(), scan_.partial}); }
  struct Seen {
    std::size_t points;
    bool partial;
  };
  std::vector<Seen> scans;

 private:
  core::LidarScan scan_;
};

// Inside a closed room every beam returns, so a revolution carries every firing.
World room() {
  return World(std::nullopt, {Solid{make_box({0, 0, 5}, {60, 60, 20}, 0.3f), Material{}}});
}

TEST(LidarStream, PacketCadenceAndAzimuthAdvanceAt600Rpm) {
  const World world = room();
  const Trajectory still = standing_still();
  LidarSimConfig config;
  config.start_ns = 5'000'000'000;
  LidarSimulator sim(world, still, lidar_above_body(1.8), config);
  core::TimeNs previous_send = 0;
  std::uint32_t previous_timestamp = 0;
  int previous_azimuth = -1;
  for (int n = 0; n < 800; ++n) {
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    const LidarPacketInfo info = sim.next_packet(bytes, send, {});
    EXPECT_EQ(send - info.first_firing_ns, 1'327'104);
    vd::DataPacket parsed{};
    ASSERT_EQ(vd::parse_data_packet(bytes, parsed), vd::PacketStatus::kOk);
    EXPECT_EQ(parsed.return_mode, vd::kReturnStrongest);
    EXPECT_EQ(parsed.product_id, vd::kProductVlp16);
    EXPECT_EQ(parsed.timestamp_us, info.timestamp_us);
    // Within a packet: 3600 deg/s * 110.592 us = 0.398 deg per block.
    for (std::size_t b = 1; b < 12; ++b) {
      const int step =
          (parsed.blocks[b].azimuth_cdeg - parsed.blocks[b - 1].azimuth_cdeg + 36000) % 36000;
      EXPECT_NEAR(step, 39.8, 1.0);
    }
    if (n > 0) {
      EXPECT_EQ(send - previous_send, 1'327'104);
      const auto dt = static_cast<std::int64_t>(parsed.timestamp_us) - previous_timestamp;
      EXPECT_TRUE(dt == 1327 || dt == 1328) << dt;
      // 3600 deg/s * 1327.104 us = 4.7776 deg per packet.
      const int step = (parsed.blocks[0].azimuth_cdeg - previous_azimuth + 36000) % 36000;
      EXPECT_NEAR(step, 477.76, 1.0);
    }
    previous_send = send;
    previous_timestamp = parsed.timestamp_us;
    previous_azimuth = parsed.blocks[0].azimuth_cdeg;
  }
}

TEST(LidarStream, ScanAssemblerSeesWholeRevolutionsWithoutGaps) {
  const World world = room();
  const Trajectory still = standing_still();
  LidarSimConfig config;
  config.start_ns = 7'000'000'000;
  config.azimuth_at_start_deg = 123.0;
  config.returns.dropouts = false;  // so that every firing is a point
  LidarSimulator sim(world, still, lidar_above_body(1.8), config);
  SizeSink sink;
  vd::ScanAssembler assembler({}, sink);
  for (int n = 0; n < 754; ++n) {  // one second
    Vlp16DataPacket bytes;
    core::TimeNs send = 0;
    sim.next_packet(bytes, send, {});
    ASSERT_EQ(assembler.add_packet(bytes, send + 150'000), vd::PacketStatus::kOk);
  }
  const vd::ScanAssemblerStats& s = assembler.stats();
  EXPECT_EQ(s.gaps, 0u);
  EXPECT_EQ(s.missing_packets, 0u);
  EXPECT_EQ(s.overlapping, 0u);
  EXPECT_EQ(s.out_of_order, 0u);
  EXPECT_EQ(s.bad_timestamp, 0u);
  EXPECT_EQ(s.time_jumps, 0u);
  EXPECT_NEAR(assembler.rotation_rate_hz(), 10.0, 0.01);
  // Started mid-revolution, so the first scan is short; then 9 whole ones.
  ASSERT_GE(sink.scans.size(), 9u);
  for (std::size_t i = 1; i < sink.scans.size(); ++i) {
    EXPECT_FALSE(sink.scans[i].partial);
    // 384 firings per 1327.104 us over 0.1 s: 28,935 per revolution.
    EXPECT_NEAR(static_cast<double>(sink.scans[i].points), 28'935.0, 32.0) << "scan " << i;
  }
  EXPECT_EQ(sim.stats().returned, 754u * 384u);
}

}  // namespace
}  // namespace lrodom::sim
