// The LiDAR capture of a run, read back with the project's own pcap reader and Velodyne driver:
// every decoded point lies on a surface of the known world, the pedestrian's labelled boxes hold
// the points that hit it, the deleted window is absent, and the labels count what happened.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "drivers/capture/pcap_udp_reader.hpp"
#include "drivers/velodyne/packet_decoder.hpp"
#include "drivers/velodyne/scan_assembler.hpp"
#include "drivers/velodyne/velodyne_packet.hpp"
#include "test/tools/sim/runner/check_scenario.hpp"

namespace lrodom::sim {
namespace {

using namespace test;  // NOLINT: this directory's fixture
namespace vd = drivers::velodyne;

struct DecodedPoint {
  core::TimeNs sensor_ns;
  Eigen::Vector3d lidar;  // LiDAR frame
};

class CollectingSink : public vd::ScanSink {
 public:
  CollectingSink() : scan_(40'000) {}
  core::LidarScan* begin_scan() noexcept override { return &scan_; }
  void publish_scan() noexcept override {
    const auto pts = scan_.points();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      points.push_back({scan_.point_time(i), Eigen::Vector3d(pts[i].x, pts[i].y, pts[i].z)});
    }
    ++scans;
  }
  std::vector<DecodedPoint> points;
  int scans = 0;

 private:
  core::LidarScan scan_;
};

struct Capture {
  std::vector<DecodedPoint> points;
  std::vector<core::TimeNs> data_capture_times;
  std::vector<std::uint32_t> data_timestamps_us;
  std::vector<vd::PositionPacket> positions;
  vd::ScanAssemblerStats stats;
};

Capture read_capture(const std::string& path) {
  const std::array<std::uint16_t, 2> ports = {2368, 8308};
  std::string error;
  auto reader = drivers::capture::PcapUdpReader::open(path, ports, error);
  EXPECT_TRUE(reader) << error;
  Capture c;
  if (!reader) return c;
  CollectingSink sink;
  vd::ScanAssemblerConfig config;
  config.model = core::LidarModel::kVlp16;
  vd::ScanAssembler assembler(config, sink);
  drivers::capture::CapturedDatagram d;
  while (reader->next(d) == drivers::capture::ReadStatus::kDatagram) {
    if (d.dst_port == 2368) {
      c.data_capture_times.push_back(d.capture_time_ns);
      vd::DataPacket parsed{};
      EXPECT_EQ(vd::parse_data_packet(d.payload, parsed), vd::PacketStatus::kOk);
      c.data_timestamps_us.push_back(parsed.timestamp_us);
      assembler.add_packet(d.payload, d.capture_time_ns);
    } else {
      vd::PositionPacket p{};
      EXPECT_EQ(vd::parse_position_packet(d.payload, p), vd::PacketStatus::kOk);
      c.positions.push_back(p);
    }
  }
  assembler.flush();
  c.points = std::move(sink.points);
  c.stats = assembler.stats();
  return c;
}

Eigen::Isometry3d world_from_lidar(const Scenario& s, core::TimeNs t) {
  const BodyState b = s.trajectory.state(t);
  Eigen::Isometry3d world_from_body = Eigen::Isometry3d::Identity();
  world_from_body.linear() = b.orientation.toRotationMatrix();
  world_from_body.translation() = b.position;
  return world_from_body * s.lidar.body_from_lidar;
}

// The pedestrian's box at time t, interpolated between the label lines around it.
struct LabelledBox {
  Eigen::Vector3d center;
  Eigen::Vector3d size;
  double yaw;
  bool contains(const Eigen::Vector3d& p, double margin) const {
    const Eigen::Vector3d d = p - center;
    const double lx = std::cos(yaw) * d.x() + std::sin(yaw) * d.y();
    const double ly = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
    return std::abs(lx) <= size.x() / 2 + margin && std::abs(ly) <= size.y() / 2 + margin &&
           std::abs(d.z()) <= size.z() / 2 + margin;
  }
};

LabelledBox box_at(const Csv& objects, core::TimeNs t) {
  std::size_t i = 0;
  while (i + 2 < objects.size() && objects.integer(i + 1, "t_ns") <= t) ++i;
  const double t0 = static_cast<double>(objects.integer(i, "t_ns"));
  const double t1 = static_cast<double>(objects.integer(i + 1, "t_ns"));
  const double a = std::clamp((static_cast<double>(t) - t0) / (t1 - t0), 0.0, 1.0);
  const auto lerp = [&](const char* key) {
    return (1 - a) * objects.number(i, key) + a * objects.number(i + 1, key);
  };
  // Yaw flips by pi where the walker turns; take the nearer line's then.
  const std::size_t nearer = a < 0.5 ? i : i + 1;
  return {{lerp("center_x"), lerp("center_y"), lerp("center_z")},
          {objects.number(i, "length"), objects.number(i, "width"), objects.number(i, "height")},
          objects.number(nearer, "yaw_rad")};
}

class RunLidar : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = make_check_scenario(7).release();
    run_ = new RunDir(*scenario_);
    capture_ = new Capture(read_capture(run_->file("lidar.pcap")));
  }
  static void TearDownTestSuite() {
    delete capture_;
    delete run_;
    delete scenario_;
  }
  static Scenario* scenario_;
  static RunDir* run_;
  static Capture* capture_;
};
Scenario* RunLidar::scenario_ = nullptr;
RunDir* RunLidar::run_ = nullptr;
Capture* RunLidar::capture_ = nullptr;

TEST_F(RunLidar, EveryDecodedPointLiesOnASurfaceOfTheWorld) {
  const Csv objects(run_->file("labels/objects.csv"));
  // Surfaces within 5 mm: the 2 mm distance step (1 mm either way), the packets' 0.01 deg
  // azimuth step (up to 2 mm off an oblique wall 25 m away), float coordinates and the 1 us
  // timestamp resolution (1 um of travel).
  constexpr double kTol = 0.005;
  std::size_t ground = 0, wall = 0, pole = 0, walker = 0, checked = 0;
  for (const DecodedPoint& p : capture_->points) {
    const core::TimeNs t = scenario_->lidar.sim.clock.to_true(p.sensor_ns);
    // Smoke returns come from inside the plume, not from a surface; its density profile fades
    // out over 1 ms after kSmokeEnd.
    if (t >= kSmokeBegin && t < kSmokeEnd + 2'000'000) continue;
    ++checked;
    const Eigen::Vector3d w = world_from_lidar(*scenario_, t) * p.lidar;
    const double pole_distance =
        std::hypot(w.x() - kPoleXy.x(), w.y() - kPoleXy.y()) - static_cast<double>(kPoleRadius);
    if (box_at(objects, t).contains(w, kTol)) {
      ++walker;
    } else if (std::abs(w.z()) < kTol) {
      ++ground;
    } else if (w.z() <= 4 + kTol &&
               ((std::abs(w.x() - kWallFaceX) < kTol && std::abs(w.y()) <= 15 + kTol) ||
                (std::abs(std::abs(w.y()) - 15) < kTol && w.x() > kWallFaceX - kTol &&
                 w.x() < kWallFaceX + 1 + kTol))) {  // its front face or an end
      ++wall;
    } else if (std::abs(pole_distance) < kTol && w.z() <= 4 + kTol) {
      ++pole;
    } else {
      ADD_FAILURE() << "point off every surface at t = " << t - kStart << " ns: " << w.transpose();
      if (checked - ground - wall - pole - walker > 10) return;
    }
  }
  EXPECT_GT(checked, 100'000u);
  EXPECT_GT(ground, 10'000u);
  EXPECT_GT(wall, 10'000u);
  EXPECT_GT(pole, 50u);
  EXPECT_GT(walker, 200u);
}

TEST_F(RunLidar, ThePedestriansBoxesHoldExactlyThePointsThatHitIt) {
  // With noise and drop-outs off, every beam whose surface is the pedestrian returns, outside
  // smoke: per scan, the decoded points inside the labelled boxes must number moving_hits.
  const Csv objects(run_->file("labels/objects.csv"));
  const Csv scans(run_->file("labels/lidar_scans.csv"));
  std::size_t compared = 0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const core::TimeNs first = scans.integer(i, "first_ns");
    const core::TimeNs last = scans.integer(i, "last_ns");
    if (scans.integer(i, "deleted_rays") > 0 || last >= kSmokeBegin) continue;
    long long inside = 0;
    for (const DecodedPoint& p : capture_->points) {
      const core::TimeNs t = scenario_->lidar.sim.clock.to_true(p.sensor_ns);
      if (t < first || t > last) continue;
      const Eigen::Vector3d w = world_from_lidar(*scenario_, t) * p.lidar;
      // 3 mm: the points' own error; ground points at the walker's feet stay below 3 mm up.
      inside += box_at(objects, t).contains(w, 0.003) && w.z() > 0.003;
    }
    // A beam may graze a box edge on the far side of the 3 mm margin: one point either way.
    EXPECT_NEAR(static_cast<double>(inside), static_cast<double>(scans.integer(i, "moving_hits")),
                1.0)
        << "scan " << i;
    ++compared;
  }
  EXPECT_GE(compared, 15u);
}

TEST_F(RunLidar, TheDeletedWindowIsMissingAndTheDriverCountsTheHole) {
  // The window drops the packets whose first firing lies in it, so the packet that starts just
  // before it keeps its later firings.
  for (const DecodedPoint& p : capture_->points) {
    const core::TimeNs t = scenario_->lidar.sim.clock.to_true(p.sensor_ns);
    ASSERT_FALSE(t >= kDeletedBegin + kVlp16PacketNs && t < kDeletedEnd) << t - kStart;
  }
  // 0.3 s of 754 packets/s is about 226 packets, in one hole.
  EXPECT_EQ(capture_->stats.gaps, 1u);
  EXPECT_NEAR(static_cast<double>(capture_->stats.missing_packets), 0.3 / 1327.104e-6, 2.0);
  EXPECT_EQ(capture_->stats.out_of_order, 0u);
  EXPECT_EQ(capture_->stats.overlapping, 0u);
}

TEST_F(RunLidar, CaptureTimesTrailTheFiringsByTheNetworkLatency) {
  // The packet leaves 1327.104 us after its first firing and arrives latency + |jitter| later;
  // its timestamp is the sensor clock of the first firing. So capture - to_true(timestamp) is
  // 1327 us + 150 us + a half-normal of 40 us sigma, and never less than 1477 us.
  ASSERT_FALSE(capture_->data_capture_times.empty());
  for (std::size_t i = 1; i < capture_->data_capture_times.size(); ++i) {
    ASSERT_GT(capture_->data_capture_times[i], capture_->data_capture_times[i - 1]);
  }
  // The run starts on the hour (10:00:00 UTC), so the timestamp needs no hour of its own.
  std::vector<double> delays_us;
  for (std::size_t i = 0; i < capture_->data_capture_times.size(); ++i) {
    const core::TimeNs sensor =
        kStart + static_cast<core::TimeNs>(capture_->data_timestamps_us[i]) * 1000;
    const core::TimeNs first_firing = scenario_->lidar.sim.clock.to_true(sensor);
    delays_us.push_back(static_cast<double>(capture_->data_capture_times[i] - first_firing) / 1e3);
  }
  std::sort(delays_us.begin(), delays_us.end());
  // Timestamps are whole microseconds, hence 1 us of slack; the median of |N(0, 40 us)| is
  // 27 us; the 100 Mbit/s link adds nothing at 754 packets/s but after a position packet.
  EXPECT_GE(delays_us.front(), 1327.104 + 150.0 - 1.0);
  EXPECT_NEAR(delays_us[delays_us.size() / 2], 1327.104 + 150.0 + 27.0, 6.0);
  EXPECT_LT(delays_us.back(), 1327.104 + 150.0 + 250.0);
  const std::size_t packets = capture_->data_capture_times.size();
  // 3 s at 754.1 packets/s, less the deleted 0.3 s.
  EXPECT_NEAR(static_cast<double>(packets), 2.7 / 1327.104e-6, 3.0);
  EXPECT_EQ(run_->summary().lidar.data_packets, packets);
}

TEST_F(RunLidar, PositionPacketsComeEverySensorSecondWithALockedFix) {
  // The sensor clock runs 1.7 ms ahead, so its whole seconds 1, 2 and 3 after the start fall
  // 1.7 ms before the true ones: three packets inside the 3 s run, none in the deleted window.
  ASSERT_EQ(capture_->positions.size(), 3u);
  for (const vd::PositionPacket& p : capture_->positions) {
    EXPECT_EQ(p.timestamp_us % 1'000'000, 0u);
    EXPECT_EQ(p.pps(), vd::PpsStatus::kLocked);
    const std::string nmea(p.nmea_sentence());
    EXPECT_EQ(nmea.rfind("$GPRMC,", 0), 0u) << nmea;
    EXPECT_NE(nmea.find(",A,48"), std::string::npos) << nmea;
    // The fix's time is the packet's second: the run starts at 10:00:00 UTC.
    const unsigned second = p.timestamp_us / 1'000'000;
    char hhmmss[16];
    std::snprintf(hhmmss, sizeof hhmmss, "10%02u%02u", second / 60, second % 60);
    EXPECT_EQ(nmea.substr(7, 6), hhmmss) << nmea;
  }
}

TEST_F(RunLidar, ScanLabelsCountSmokeAndDeletion) {
  const Csv scans(run_->file("labels/lidar_scans.csv"));
  // 3 s at 10 scans/s: 30 turns, and a sliver of a 31st from the last packet, which fires up to
  // 1.3 ms past the end.
  ASSERT_EQ(scans.size(), 31u);
  std::size_t degraded = 0, fully_deleted = 0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const core::TimeNs first = scans.integer(i, "first_ns");
    const core::TimeNs last = scans.integer(i, "last_ns");
    const bool in_smoke = first >= kSmokeBegin && last < kSmokeEnd;
    const bool clear = last < kSmokeBegin || first >= kSmokeEnd + 1'000'000;
    if (in_smoke) {
      // k = 5 / m: a ray keeps exp(-5 * d) of its light; every surface here is > 1 m away.
      EXPECT_EQ(scans.integer(i, "degraded"), 1) << i;
      EXPECT_GT(scans.number(i, "affected_fraction"), 0.95) << i;
      for (int sector = 0; sector < 8; ++sector) {
        EXPECT_GT(scans.number(i, "sector" + std::to_string(sector)), 0.9) << i << " " << sector;
        EXPECT_GT(scans.number(i, "radar_sector" + std::to_string(sector)), 0.9) << i;
      }
    }
    if (clear) {
      EXPECT_EQ(scans.integer(i, "degraded"), 0) << i;
      EXPECT_EQ(scans.integer(i, "smoke_lost") + scans.integer(i, "smoke_returns"), 0) << i;
    }
    degraded += static_cast<std::size_t>(scans.integer(i, "degraded"));
    // The run starts at azimuth 0, so its first scan is a whole turn; the last is cut short.
    EXPECT_EQ(scans.integer(i, "partial"), i + 1 == scans.size() ? 1 : 0);
    if (first >= kDeletedBegin + kVlp16PacketNs && last < kDeletedEnd - kVlp16PacketNs) {
      EXPECT_EQ(scans.integer(i, "deleted_rays"), scans.integer(i, "rays"));
      ++fully_deleted;
    }
    if (last < kDeletedBegin - 2'000'000 || first >= kDeletedEnd + 2'000'000) {
      EXPECT_EQ(scans.integer(i, "deleted_rays"), 0) << i;
    }
    // The walker is in view (10 m ahead) throughout; the last scan is a sliver of a turn.
    if (!in_smoke && i + 1 < scans.size()) {
      EXPECT_GT(scans.integer(i, "moving_hits"), 0) << i;
    }
  }
  // 0.5 s of smoke: 5 scans, the ones overlapping its edges possibly too.
  EXPECT_GE(degraded, 4u);
  EXPECT_LE(degraded, 6u);
  EXPECT_GE(fully_deleted, 1u);
  EXPECT_EQ(run_->summary().lidar.degraded_scans, degraded);
}

}  // namespace
}  // namespace lrodom::sim
