// Scan assembly over synthetic packet streams whose truth is the generator's: a head turning at
// a known speed from a known azimuth, packets dropped, duplicated or corrupted on purpose.

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <vector>

#include "drivers/velodyne/scan_assembler.hpp"
#include "test/drivers/velodyne/synthetic_packets.hpp"

namespace lrodom::drivers::velodyne {
namespace {

using core::LidarScan;
using core::TimeNs;
using test::Vlp16Stream;

// 1.8e9 s is a whole number of hours, so the sensor's hour starts there.
constexpr TimeNs kHourStart = 1'800'000'000LL * core::kNsPerSec;

// Keeps a copy of every published scan; can refuse scans to play a full ring.
class CollectingSink : public ScanSink {
 public:
  explicit CollectingSink(std::size_t capacity) : working_(capacity) {}
  LidarScan* begin_scan() noexcept override { return refuse_next_ > 0 ? refuse() : &working_; }
  void publish_scan() noexcept override {
    scans.push_back(std::make_unique<LidarScan>(working_.capacity()));
    scans.back()->copy_from(working_);
  }
  void refuse_scans(int n) { refuse_next_ = n; }
  std::vector<std::unique_ptr<LidarScan>> scans;

 private:
  LidarScan* refuse() noexcept {
    --refuse_next_;
    return nullptr;
  }
  LidarScan working_;
  int refuse_next_ = 0;
};

struct Harness {
  explicit Harness(ScanAssemblerConfig config = {}, std::size_t sink_capacity = 60000)
      : sink(sink_capacity), assembler(config, sink) {}
  void feed(const Vlp16Stream& s, int first, int last_exclusive, std::set<int> skip = {}) {
    for (int n = first; n < last_exclusive; ++n) {
      if (skip.count(n) != 0) continue;
      EXPECT_EQ(assembler.add_packet(s.packet(n), s.receive_ns(n, kHourStart)), PacketStatus::kOk);
    }
  }
  std::size_t total_points() const {
    std::size_t n = 0;
    for (const auto& s : sink.scans) n += s->size();
    return n;
  }
  CollectingSink sink;
  ScanAssembler assembler;
};

void expect_monotonic_and_within(const LidarScan& scan) {
  const auto pts = scan.points();
  ASSERT_FALSE(pts.empty());
  EXPECT_EQ(pts.front().time_offset_ns, 0u);
  for (std::size_t i = 1; i < pts.size(); ++i) {
    EXPECT_LT(pts[i - 1].time_offset_ns, pts[i].time_offset_ns) << "point " << i;
  }
  EXPECT_EQ(scan.point_time(pts.size() - 1), scan.end_ns);
}

// Firing azimuth of a VLP-16 point (no beam offsets on this model).
int azimuth_of(const core::LidarPoint& p) { return p.azimuth_cdeg; }

TEST(ScanAssembler, ContinuousStreamCutsWholeRevolutionsAtZero) {
  const Vlp16Stream stream;  // 600 rpm from 90 deg: 75.35 packets per turn
  Harness h;
  h.feed(stream, 0, 300);
  h.assembler.flush();
  // The head crosses 0 deg after 56.5, 131.9, 207.2 and 282.6 packets: five scans.
  ASSERT_EQ(h.sink.scans.size(), 5u);
  EXPECT_EQ(h.total_points(), 300u * 384u);
  EXPECT_TRUE(h.sink.scans.front()->partial);  // began at 90 deg
  EXPECT_TRUE(h.sink.scans.back()->partial);   // capture ended mid-turn
  for (std::size_t i = 1; i + 1 < h.sink.scans.size(); ++i) {
    const LidarScan& s = *h.sink.scans[i];
    SCOPED_TRACE(i);
    EXPECT_FALSE(s.partial);
    EXPECT_EQ(s.sequence, i);
    expect_monotonic_and_within(s);
    // One firing sequence (55.296 us) turns the head 0.2 deg: the cut lands within it.
    EXPECT_LT(azimuth_of(s.points().front()), 20);
    EXPECT_GT(azimuth_of(s.points().back()), 35980);
    // 100 ms per turn: 1808 or 1809 firing sequences of 16 lasers.
    EXPECT_GE(s.size(), 1808u * 16);
    EXPECT_LE(s.size(), 1809u * 16);
    EXPECT_NEAR(core::to_seconds(s.end_ns - s.start_ns), 0.1, 0.0002);
    EXPECT_EQ(s.counters.gaps, 0u);
    EXPECT_EQ(s.counters.invalid_returns, 0u);
    // Consecutive scans touch: the next starts one laser slot (2.304 us) or one recharge gap
    // (55.296 - 15 x 2.304 = 20.736 us) after this one ends.
    const LidarScan& prev = *h.sink.scans[i - 1];
    EXPECT_GT(s.start_ns, prev.end_ns);
    EXPECT_LE(s.start_ns - prev.end_ns, 20736);
  }
  // The first point's time is the packet's top-of-hour time on the host base.
  EXPECT_EQ(h.sink.scans.front()->start_ns, kHourStart + 1'000'000'000LL);
  EXPECT_EQ(h.assembler.stats().scans_published, 5u);
  EXPECT_EQ(h.assembler.stats().partial_scans, 2u);
  EXPECT_EQ(h.assembler.model(), core::LidarModel::kVlp16);
  // A turn spans 75.35 packet periods, so 76 or 77 packets contribute to it.
  EXPECT_GE(h.sink.scans[2]->counters.packets, 76u);
  EXPECT_LE(h.sink.scans[2]->counters.packets, 77u);
}

TEST(ScanAssembler, ConfigurableCutAzimuth) {
  const Vlp16Stream stream;
  ScanAssemblerConfig config;
  config.cut_azimuth_deg = 180.0;
  Harness h(config);
  h.feed(stream, 0, 200);
  ASSERT_GE(h.sink.scans.size(), 2u);
  for (std::size_t i = 1; i < h.sink.scans.size(); ++i) {
    const int first = azimuth_of(h.sink.scans[i]->points().front());
    EXPECT_GE(first, 18000);
    EXPECT_LT(first, 18020);
  }
}

TEST(ScanAssembler, LossInsideARevolutionIsCountedNotMerged) {
  const Vlp16Stream stream;
  Harness h;
  h.feed(stream, 0, 300, {100, 101, 102, 103, 104});
  h.assembler.flush();
  ASSERT_EQ(h.sink.scans.size(), 5u);
  EXPECT_EQ(h.sink.scans[1]->counters.gaps, 1u);
  EXPECT_EQ(h.sink.scans[1]->counters.missing_packets, 5u);
  EXPECT_FALSE(h.sink.scans[1]->partial);
  for (std::size_t i : {0u, 2u, 3u, 4u}) EXPECT_EQ(h.sink.scans[i]->counters.gaps, 0u) << i;
  EXPECT_EQ(h.total_points(), 295u * 384u);
  EXPECT_EQ(h.assembler.stats().gaps, 1u);
  EXPECT_EQ(h.assembler.stats().missing_packets, 5u);
}

TEST(ScanAssembler, LossAcrossTheCutClosesTheOldScanAndFlagsTheNewOne) {
  const Vlp16Stream stream;
  Harness h;
  std::set<int> lost;
  for (int n = 125; n <= 140; ++n) lost.insert(n);  // the 0 deg crossing is at 131.9
  h.feed(stream, 0, 300, lost);
  h.assembler.flush();
  ASSERT_EQ(h.sink.scans.size(), 5u);
  const LidarScan& before = *h.sink.scans[1];
  const LidarScan& after = *h.sink.scans[2];
  EXPECT_EQ(before.counters.gaps, 1u);
  EXPECT_EQ(before.counters.missing_packets, 16u);
  // Its last packet (124) ends (125 - 56.5) / 75.35 turns = 327 deg past the cut.
  EXPECT_NEAR(azimuth_of(before.points().back()), 32700, 100);
  // Packet 141 fires at (141 - 131.9) / 75.35 turns = 43 deg past the cut.
  EXPECT_TRUE(after.partial);
  EXPECT_NEAR(azimuth_of(after.points().front()), 4350, 100);
  EXPECT_EQ(after.counters.gaps, 0u);
  EXPECT_FALSE(h.sink.scans[3]->partial);
}

TEST(ScanAssembler, LossLongerThanARevolutionNeverMergesTurns) {
  const Vlp16Stream stream;
  Harness h;
  std::set<int> lost;
  for (int n = 100; n <= 220; ++n) lost.insert(n);  // 121 packets: 1.6 turns
  h.feed(stream, 0, 300, lost);
  h.assembler.flush();
  ASSERT_EQ(h.sink.scans.size(), 4u);
  EXPECT_EQ(h.sink.scans[1]->counters.gaps, 1u);
  EXPECT_EQ(h.sink.scans[1]->counters.missing_packets, 121u);
  EXPECT_TRUE(h.sink.scans[2]->partial);
  for (const auto& s : h.sink.scans) {
    EXPECT_LE(s->end_ns - s->start_ns, 100'200'000);
    expect_monotonic_and_within(*s);
  }
}

TEST(ScanAssembler, LossOfMoreThanHalfATurnAcrossTheCutNeverMerges) {
  const Vlp16Stream stream;
  Harness h;
  std::set<int> lost;
  for (int n = 120; n <= 172; ++n) lost.insert(n);  // 0.70 turn, over the crossing at 131.9
  h.feed(stream, 0, 300, lost);
  h.assembler.flush();
  ASSERT_EQ(h.sink.scans.size(), 5u);
  EXPECT_EQ(h.sink.scans[1]->counters.gaps, 1u);
  EXPECT_EQ(h.sink.scans[1]->counters.missing_packets, 53u);
  EXPECT_TRUE(h.sink.scans[2]->partial);  // starts (173 - 131.9) / 75.35 turns = 196 deg in
  for (const auto& s : h.sink.scans) {
    EXPECT_LE(s->end_ns - s->start_ns, 100'200'000);
    expect_monotonic_and_within(*s);
  }
}

TEST(ScanAssembler, PacketsWithoutEchoAcrossTheCutNeverMerge) {
  const Vlp16Stream stream;
  Vlp16Stream sky = stream;  // same head, same timing, nothing returns
  sky.distance_raw = 0;
  Harness h;
  for (int n = 0; n < 300; ++n) {
    const Vlp16Stream& s = n >= 100 && n < 170 ? sky : stream;  // 0.93 turn of open sky
    h.assembler.add_packet(s.packet(n), s.receive_ns(n, kHourStart));
  }
  h.assembler.flush();
  EXPECT_EQ(h.assembler.stats().gaps, 0u);
  EXPECT_EQ(h.assembler.stats().invalid_returns, 70u * 384u);
  for (const auto& s : h.sink.scans) EXPECT_LE(s->end_ns - s->start_ns, 100'200'000);
  EXPECT_EQ(h.total_points(), 230u * 384u);
}

TEST(ScanAssembler, SensorClockSteppingBackRestartsTheTimeline) {
  Vlp16Stream before;
  before.start_us = 100'000'000;  // 100 s past the hour
  Vlp16Stream after = before;
  after.start_us = before.start_us - 10'000'000;  // PPS lock moved the clock back 10 s
  Harness h;
  for (int n = 0; n < 100; ++n) {
    h.assembler.add_packet(before.packet(n), before.receive_ns(n, kHourStart));
  }
  // The receive clock goes on; the sensor's restarts 10 s earlier.
  const TimeNs receive_shift = before.receive_ns(100, kHourStart) - after.receive_ns(100, kHourStart);
  for (int n = 100; n < 300; ++n) {
    h.assembler.add_packet(after.packet(n), after.receive_ns(n, kHourStart) + receive_shift);
  }
  h.assembler.flush();
  EXPECT_EQ(h.assembler.stats().time_jumps, 1u);
  // Two packets behind the old timeline are dropped before the third confirms the step.
  EXPECT_EQ(h.assembler.stats().out_of_order, 2u);
  EXPECT_EQ(h.total_points(), 298u * 384u);
  // The revolution open at the step is cut short and flagged; whole ones follow.
  ASSERT_GE(h.sink.scans.size(), 4u);
  EXPECT_TRUE(h.sink.scans[1]->partial);
  EXPECT_FALSE(h.sink.scans[3]->partial);
}

TEST(ScanAssembler, ForwardStepLongerThanARevolutionRestartsWithoutInventingLosses) {
  Vlp16Stream before;
  Vlp16Stream after = before;
  after.start_us = before.start_us + 600'000'000;  // 10 min ahead
  Harness h;
  for (int n = 0; n < 100; ++n) {
    h.assembler.add_packet(before.packet(n), before.receive_ns(n, kHourStart));
  }
  for (int n = 100; n < 200; ++n) {
    h.assembler.add_packet(after.packet(n), after.receive_ns(n, kHourStart));
  }
  EXPECT_EQ(h.assembler.stats().time_jumps, 1u);
  EXPECT_EQ(h.assembler.stats().missing_packets, 0u);
}

TEST(ScanAssembler, ReceiveTimeSourceKeepsPacketsThatShareAReadTime) {
  const Vlp16Stream stream;
  ScanAssemblerConfig config;
  config.time_source = PacketTimeSource::kReceive;
  Harness h(config);
  // Batches of 8 datagrams read without kernel timestamps carry one read time each.
  for (int n = 0; n < 160; ++n) {
    h.assembler.add_packet(stream.packet(n), stream.receive_ns(n / 8 * 8 + 7, kHourStart));
  }
  h.assembler.flush();
  EXPECT_EQ(h.assembler.stats().out_of_order, 0u);
  EXPECT_EQ(h.total_points(), 160u * 384u);
}

TEST(ScanAssembler, PacketsOverlappingInTimeAreDroppedNotInterleaved) {
  // Stamped 600 us apart while a VLP-16 packet lasts 1327 us: what an HDL-32E stream (one
  // packet per 553 us) decoded as a VLP-16 looks like.
  const Vlp16Stream stream;
  Harness h;
  for (int n = 0; n < 200; ++n) {
    auto packet = stream.packet(n);
    const std::uint32_t ts = stream.start_us + 600u * static_cast<std::uint32_t>(n);
    for (int i = 0; i < 4; ++i) packet[1200 + i] = static_cast<std::uint8_t>(ts >> (8 * i));
    h.assembler.add_packet(packet, kHourStart + ts * 1000LL + 2'000'000);
  }
  h.assembler.flush();
  // Every second or third packet starts before its predecessor's last firing.
  EXPECT_GT(h.assembler.stats().overlapping, 90u);
  EXPECT_EQ(h.total_points(), (200u - h.assembler.stats().overlapping) * 384u);
  for (const auto& s : h.sink.scans) expect_monotonic_and_within(*s);
}

TEST(ScanAssembler, DuplicateOrReorderedPacketsAreDropped) {
  const Vlp16Stream stream;
  Harness h;
  h.feed(stream, 0, 51);
  EXPECT_EQ(h.assembler.add_packet(stream.packet(50), stream.receive_ns(50, kHourStart)),
            PacketStatus::kOk);
  EXPECT_EQ(h.assembler.add_packet(stream.packet(40), stream.receive_ns(40, kHourStart)),
            PacketStatus::kOk);
  h.feed(stream, 51, 120);
  h.assembler.flush();
  EXPECT_EQ(h.assembler.stats().out_of_order, 2u);
  EXPECT_EQ(h.total_points(), 120u * 384u);
  for (const auto& s : h.sink.scans) expect_monotonic_and_within(*s);
}

TEST(ScanAssembler, MalformedPacketsBetweenGoodOnesLoseNothing) {
  const Vlp16Stream stream;
  Harness h;
  for (int n = 0; n < 150; ++n) {
    h.assembler.add_packet(stream.packet(n), stream.receive_ns(n, kHourStart));
    if (n % 10 == 0) {
      auto bad = stream.packet(n);
      bad.resize(1000);
      EXPECT_EQ(h.assembler.add_packet(bad, 0), PacketStatus::kWrongLength);
      bad = stream.packet(n);
      bad[300] = 0x00;
      EXPECT_EQ(h.assembler.add_packet(bad, 0), PacketStatus::kBadBlockFlag);
    }
  }
  h.assembler.flush();
  EXPECT_EQ(h.total_points(), 150u * 384u);
  EXPECT_EQ(h.assembler.stats().wrong_length, 15u);
  EXPECT_EQ(h.assembler.stats().bad_block_flag, 15u);
  EXPECT_EQ(h.assembler.stats().gaps, 0u);
}

TEST(ScanAssembler, FullSinkDropsWholeScansAndRecovers) {
  const Vlp16Stream stream;
  Harness h;
  h.feed(stream, 0, 100);  // scan 0 published at the first crossing, scan 1 open
  h.sink.refuse_scans(1);  // scan 2 finds no room
  h.feed(stream, 100, 300);
  h.assembler.flush();
  EXPECT_EQ(h.assembler.stats().scans_dropped, 1u);
  EXPECT_EQ(h.assembler.stats().scans_published, 4u);
  ASSERT_EQ(h.sink.scans.size(), 4u);
  EXPECT_EQ(h.sink.scans[2]->sequence, 3u);  // the sequence shows the hole
}

TEST(ScanAssembler, OverflowIsCounted) {
  const Vlp16Stream stream;
  ScanAssemblerConfig config;
  config.scan_capacity = 1000;
  Harness h(config, 1000);
  h.feed(stream, 0, 100);
  h.assembler.flush();
  EXPECT_EQ(h.total_points() + h.assembler.stats().overflow_points, 100u * 384u);
  for (const auto& s : h.sink.scans) EXPECT_EQ(s->size(), 1000u);
}

TEST(ScanAssembler, ConfiguredModelOverridesProductId) {
  Vlp16Stream stream;
  ScanAssemblerConfig config;
  config.model = core::LidarModel::kHdl32e;
  Harness h(config);
  h.feed(stream, 0, 10);
  EXPECT_EQ(h.assembler.stats().product_mismatch, 10u);
  EXPECT_EQ(h.assembler.model(), core::LidarModel::kHdl32e);
}

TEST(ScanAssembler, UnknownProductOrReturnModeIsCountedAndSkipped) {
  Vlp16Stream stream;
  Harness h;
  auto packet = stream.packet(0);
  packet[1205] = 0xA1;  // VLS-128: not supported
  EXPECT_EQ(h.assembler.add_packet(packet, stream.receive_ns(0, kHourStart)),
            PacketStatus::kUnknownProduct);
  packet = stream.packet(1);
  packet[1204] = 0x00;
  EXPECT_EQ(h.assembler.add_packet(packet, stream.receive_ns(1, kHourStart)),
            PacketStatus::kUnknownReturnMode);
  h.assembler.flush();
  EXPECT_EQ(h.assembler.stats().unknown_product, 1u);
  EXPECT_EQ(h.assembler.stats().unknown_return_mode, 1u);
  EXPECT_TRUE(h.sink.scans.empty());
}

TEST(ScanAssembler, StoppedHeadIsClosedByMaximumDuration) {
  Vlp16Stream stream;
  stream.rpm = 0.0;
  ScanAssemblerConfig config;
  config.max_scan_duration_ns = 50 * core::kNsPerMs;
  Harness h(config);
  h.feed(stream, 0, 300);  // 398 ms
  EXPECT_EQ(h.assembler.stats().stalled_scans, 7u);
  for (const auto& s : h.sink.scans) {
    EXPECT_LE(s->end_ns - s->start_ns, 50 * core::kNsPerMs);
    EXPECT_TRUE(s->partial);  // never a whole turn
  }
}

TEST(ScanAssembler, SensorClockWrappingAtTheHourKeepsTimeMonotonic) {
  Vlp16Stream stream;
  stream.start_us = 3'600'000'000u - 150'000;  // 150 ms before the top of the hour
  Harness h;
  h.feed(stream, 0, 300);
  h.assembler.flush();
  EXPECT_EQ(h.assembler.stats().gaps, 0u);
  EXPECT_EQ(h.assembler.stats().out_of_order, 0u);
  EXPECT_EQ(h.total_points(), 300u * 384u);
  for (std::size_t i = 1; i < h.sink.scans.size(); ++i) {
    EXPECT_GT(h.sink.scans[i]->start_ns, h.sink.scans[i - 1]->end_ns);
  }
}

TEST(ScanAssembler, ReceiveTimeSourceStampsFromTheHost) {
  const Vlp16Stream stream;
  ScanAssemblerConfig config;
  config.time_source = PacketTimeSource::kReceive;
  Harness h(config);
  h.feed(stream, 0, 100);
  ASSERT_FALSE(h.sink.scans.empty());
  // Receive time minus one packet duration: the sensor time plus the 500 us latency.
  EXPECT_NEAR(static_cast<double>(h.sink.scans[0]->start_ns - (kHourStart + 1'000'000'000LL)),
              500'000.0, 1000.0);
}

TEST(ScanAssembler, BadConfigurationIsRejected) {
  CollectingSink sink(10);
  ScanAssemblerConfig config;
  config.cut_azimuth_deg = 360.0;
  EXPECT_THROW(ScanAssembler(config, sink), std::invalid_argument);
  config.cut_azimuth_deg = 0.0;
  config.max_scan_duration_ns = 5 * core::kNsPerSec;
  EXPECT_THROW(ScanAssembler(config, sink), std::invalid_argument);
}

TEST(JoinTopOfHour, PicksTheHourNearestTheReference) {
  const TimeNs h11 = kHourStart + 11 * core::kNsPerHour;
  // Reference just before 11:00, packet stamped 50 ms past the hour: it is 11:00:00.05.
  EXPECT_EQ(join_top_of_hour(50'000, h11 - 100 * core::kNsPerMs), h11 + 50 * core::kNsPerMs);
  // Reference just after 11:00, packet stamped 59:59.95: it is 10:59:59.95.
  EXPECT_EQ(join_top_of_hour(3'599'950'000u, h11 + 100 * core::kNsPerMs),
            h11 - 50 * core::kNsPerMs);
  // Same hour.
  EXPECT_EQ(join_top_of_hour(1'234'567'890u, h11 + 1'234 * core::kNsPerSec),
            h11 + 1'234'567'890'000LL);
}

TEST(ScanAssembler, WorstCaseCapacityCoversTheSlowestDualReturnTurn) {
  // VLP-16 dual at 300 rpm: 0.2 s / 663.552 us = 301.4 packets of 384 returns.
  EXPECT_EQ(ScanAssembler::worst_case_points(core::LidarModel::kVlp16), (302u + 2u) * 384u);
}

}  // namespace
}  // namespace lrodom::drivers::velodyne
