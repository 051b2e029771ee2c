// The live LiDAR path end to end over loopback: the real capture's payloads sent from a plain UDP
// socket must come out of the ring as the same scans the offline path assembles from the file.

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <chrono>
#include <dirent.h>
#include <fstream>
#include <thread>
#include <vector>

#include <unistd.h>

#include "drivers/capture/pcap_udp_reader.hpp"
#include "drivers/io/lidar_driver_thread.hpp"
#include "test/drivers/io/udp_test_support.hpp"
#include "test/drivers/velodyne/synthetic_packets.hpp"
#include "test/support/wait_for.hpp"

namespace lrodom::drivers::io {
namespace {

using core::LidarScan;

struct Payloads {
  std::vector<std::vector<std::uint8_t>> data;
  std::vector<core::TimeNs> data_times;
  std::vector<std::vector<std::uint8_t>> position;
};

Payloads real_capture_payloads() {
  Payloads p;
  const std::array<std::uint16_t, 2> ports = {2368, 8308};
  std::string error;
  auto reader = capture::PcapUdpReader::open("test/data/hdl32e_real_capture.pcap", ports, error);
  EXPECT_NE(reader, nullptr) << error;
  capture::CapturedDatagram d;
  while (reader && reader->next(d) == capture::ReadStatus::kDatagram) {
    auto& out = d.dst_port == 2368 ? p.data : p.position;
    out.emplace_back(d.payload.begin(), d.payload.end());
    if (d.dst_port == 2368) p.data_times.push_back(d.capture_time_ns);
  }
  return p;
}

LidarScanRing make_ring(std::size_t slots, std::size_t capacity) {
  return LidarScanRing(slots, [&](std::size_t) { return LidarScan(capacity); });
}

LidarDriverConfig loopback_config() {
  LidarDriverConfig config;
  config.data.bind_address = "127.0.0.1";
  config.data.port = 0;
  config.position = UdpSourceConfig{};
  config.position->bind_address = "127.0.0.1";
  config.position->port = 0;
  config.assembler.model = core::LidarModel::kVlp16;
  config.poll_timeout_ms = 20;
  return config;
}

class CopySink : public velodyne::ScanSink {
 public:
  LidarScan* begin_scan() noexcept override { return &working_; }
  void publish_scan() noexcept override {
    scans.push_back(std::make_unique<LidarScan>(working_.size()));
    scans.back()->copy_from(working_);
  }
  std::vector<std::unique_ptr<LidarScan>> scans;

 private:
  LidarScan working_{60000};
};

TEST(LidarDriverThread, LoopbackDeliversTheSameScansAsTheCapture) {
  const Payloads payloads = real_capture_payloads();
  ASSERT_EQ(payloads.data.size(), 84u);
  ASSERT_EQ(payloads.position.size(), 16u);

  // Offline truth: the same payloads through the assembler in this thread.
  CopySink offline;
  velodyne::ScanAssemblerConfig assembler_config;
  assembler_config.model = core::LidarModel::kVlp16;
  velodyne::ScanAssembler assembler(assembler_config, offline);
  for (std::size_t i = 0; i < payloads.data.size(); ++i) {
    assembler.add_packet(payloads.data[i], payloads.data_times[i]);
  }
  assembler.flush();
  ASSERT_EQ(offline.scans.size(), 2u);

  LidarScanRing ring = make_ring(4, 60000);
  LidarDriverConfig config = loopback_config();
  std::string error;
  auto driver = LidarDriverThread::open(config, ring, error);
  ASSERT_NE(driver, nullptr) << error;
  driver->start();
  test_support::UdpSender sender;
  for (const auto& p : payloads.data) {
    ASSERT_EQ(sender.send_to("127.0.0.1", driver->data_port(), p), 0);
  }
  ASSERT_TRUE(test::wait_for([&] { return driver->stats().assembler.data_packets == 84; }));
  driver->stop();  // publishes the revolution in progress

  std::vector<std::unique_ptr<LidarScan>> live;
  while (const LidarScan* s = ring.try_front()) {
    live.push_back(std::make_unique<LidarScan>(s->size()));
    live.back()->copy_from(*s);
    ring.release();
  }
  ASSERT_EQ(live.size(), offline.scans.size());
  for (std::size_t k = 0; k < live.size(); ++k) {
    const LidarScan& a = *live[k];
    const LidarScan& b = *offline.scans[k];
    ASSERT_EQ(a.size(), b.size()) << k;
    EXPECT_EQ(a.partial, b.partial);
    EXPECT_EQ(a.counters.gaps, 0u);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto& pa = a.points()[i];
      const auto& pb = b.points()[i];
      ASSERT_EQ(pa.x, pb.x) << i;
      ASSERT_EQ(pa.y, pb.y);
      ASSERT_EQ(pa.z, pb.z);
      ASSERT_EQ(pa.time_offset_ns, pb.time_offset_ns);
      ASSERT_EQ(pa.ring, pb.ring);
    }
  }
  const LidarDriverStats stats = driver->stats();
  EXPECT_EQ(stats.source.data_socket.datagrams, 84u);
  EXPECT_EQ(stats.source.data_socket.truncated, 0u);
  EXPECT_EQ(stats.source.data_socket.without_kernel_timestamp, 0u);
  EXPECT_EQ(stats.assembler.scans_published, 2u);
  EXPECT_GT(driver->worker().heartbeat(), 0u);
}

std::unique_ptr<LidarDatagramSource> pcap_source(double speed) {
  const std::array<std::uint16_t, 2> ports = {2368, 8308};
  std::string error;
  auto reader = capture::PcapUdpReader::open("test/data/hdl32e_real_capture.pcap", ports, error);
  EXPECT_NE(reader, nullptr) << error;
  return std::make_unique<PcapLidarSource>(std::move(reader), 2368, speed);
}

TEST(LidarDriverThread, PcapReplayWithBackPressureGivesTheCapturesScansInOrder) {
  const Payloads payloads = real_capture_payloads();
  CopySink offline;
  velodyne::ScanAssemblerConfig assembler_config;
  assembler_config.model = core::LidarModel::kVlp16;
  velodyne::ScanAssembler assembler(assembler_config, offline);
  for (std::size_t i = 0; i < payloads.data.size(); ++i) {
    assembler.add_packet(payloads.data[i], payloads.data_times[i]);
  }
  assembler.flush();
  ASSERT_EQ(offline.scans.size(), 2u);

  LidarScanRing ring = make_ring(1, 60000);  // one slot: the replay must wait for the reader
  LidarDriverConfig config = loopback_config();
  config.wait_when_full = true;
  core::StreamWatermark watermark;
  std::string error;
  auto driver = LidarDriverThread::create(config, pcap_source(0.0), ring, error, &watermark);
  ASSERT_NE(driver, nullptr) << error;
  driver->start();
  std::vector<core::TimeNs> ends;
  ASSERT_TRUE(test::wait_for([&] {
    if (const LidarScan* s = ring.try_front()) {
      // The watermark is at or past a scan once it is in the ring, and short of the next one.
      EXPECT_GE(watermark.watermark(), s->end_ns);
      ends.push_back(s->end_ns);
      ring.release();
    }
    return driver->stats().finished && ends.size() == 2;
  }));
  driver->stop();
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0], offline.scans[0]->end_ns);
  EXPECT_EQ(ends[1], offline.scans[1]->end_ns);
  EXPECT_EQ(watermark.watermark(), core::kStreamFinished);
  EXPECT_EQ(watermark.late(), 0u);
  const LidarDriverStats stats = driver->stats();
  ASSERT_TRUE(stats.source.replay.has_value());
  EXPECT_EQ(stats.source.replay->datagrams, 100u);
  EXPECT_FALSE(stats.source.replay_failed);
  EXPECT_EQ(stats.assembler.data_packets, 84u);
  EXPECT_EQ(stats.assembler.scans_dropped, 0u);
  EXPECT_EQ(stats.position_packets, 16u);
  EXPECT_EQ(stats.scans_late, 0u);
  EXPECT_TRUE(stats.stopped);
}

TEST(LidarDriverThread, PacedPcapReplayTakesAsLongAsTheRecording) {
  LidarScanRing ring = make_ring(4, 60000);
  std::string error;
  auto driver = LidarDriverThread::create(loopback_config(), pcap_source(1.0), ring, error);
  ASSERT_NE(driver, nullptr) << error;
  const auto start = std::chrono::steady_clock::now();
  driver->start();
  ASSERT_TRUE(test::wait_for([&] { return driver->stats().finished; }));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  driver->stop();
  // The capture spans 0.110 s; the stats are published every 50 ms, so allow for that late.
  EXPECT_GE(s, 0.100);
  EXPECT_EQ(driver->stats().assembler.data_packets, 84u);
}

TEST(LidarDriverThread, FullRingDropsTheNewestScansAndCountsThem) {
  LidarScanRing ring = make_ring(1, 60000);
  LidarDriverConfig config = loopback_config();
  config.position.reset();
  std::string error;
  auto driver = LidarDriverThread::open(config, ring, error);
  ASSERT_NE(driver, nullptr) << error;
  driver->start();
  test_support::UdpSender sender;
  const lrodom::test::Vlp16Stream stream;  // 75.35 packets per turn
  for (int n = 0; n < 300; ++n) {
    ASSERT_EQ(sender.send_to("127.0.0.1", driver->data_port(), stream.packet(n)), 0);
    if (n % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(test::wait_for([&] { return driver->stats().assembler.data_packets == 300; }));
  driver->stop();
  const LidarDriverStats stats = driver->stats();
  // Five revolutions (see the assembler's tests); only the first finds the one slot free.
  EXPECT_EQ(stats.assembler.scans_published, 1u);
  EXPECT_EQ(stats.assembler.scans_dropped, 4u);
  const LidarScan* kept = ring.try_front();
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->sequence, 0u);
}

// The last publication waits for the lock: readers polling the counters as the thread stops
// cannot make it lose the final counts (the revolution stop() flushes among them).
TEST(LidarDriverThread, StoppingPublishesTheFinalCountsWhileReadersPoll) {
  LidarScanRing ring = make_ring(8, 60000);
  LidarDriverConfig config = loopback_config();
  config.position.reset();
  std::string error;
  auto driver = LidarDriverThread::open(config, ring, error);
  ASSERT_NE(driver, nullptr) << error;
  driver->start();
  test_support::UdpSender sender;
  const lrodom::test::Vlp16Stream stream;
  for (int n = 0; n < 200; ++n) {
    ASSERT_EQ(sender.send_to("127.0.0.1", driver->data_port(), stream.packet(n)), 0);
    if (n % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(test::wait_for([&] { return driver->stats().assembler.data_packets == 200; }));
  const LidarDriverStats running = driver->stats();
  EXPECT_FALSE(running.stopped);
  std::atomic<bool> reading{true};
  std::thread reader([&] {
    while (reading.load(std::memory_order_relaxed)) (void)driver->stats();
  });
  driver->stop();
  reading.store(false, std::memory_order_relaxed);
  reader.join();
  const LidarDriverStats final_stats = driver->stats();
  EXPECT_TRUE(final_stats.stopped);
  EXPECT_EQ(final_stats.assembler.data_packets, 200u);
  // The revolution in progress, flushed by stop(), partial.
  EXPECT_EQ(final_stats.assembler.scans_published, running.assembler.scans_published + 1);
  EXPECT_EQ(final_stats.assembler.partial_scans, running.assembler.partial_scans + 1);
  EXPECT_EQ(final_stats.source.wait_errors, 0u);
}

TEST(LidarDriverThread, ThreadIsNamedAndPositionPacketsAreCounted) {
  const Payloads payloads = real_capture_payloads();
  LidarScanRing ring = make_ring(2, 60000);
  LidarDriverConfig config = loopback_config();
  config.data.port = 0;
  // Put the position socket on a known free port: open one, read its port, close it.
  std::uint16_t position_port = 0;
  {
    UdpSourceConfig probe;
    probe.bind_address = "127.0.0.1";
    UdpOpenResult opened = UdpSocketSource::open(probe);
    ASSERT_TRUE(opened.source) << opened.error;
    position_port = opened.source->info().local_port;
  }
  config.position->port = position_port;
  config.thread_name = "lrodom-lidar-t";
  std::string error;
  auto driver = LidarDriverThread::open(config, ring, error);
  ASSERT_NE(driver, nullptr) << error;
  driver->start();
  test_support::UdpSender sender;
  for (const auto& p : payloads.position) ASSERT_EQ(sender.send_to("127.0.0.1", position_port, p), 0);
  ASSERT_TRUE(test::wait_for([&] { return driver->stats().position_packets == 16; }));

  bool named = false;
  if (DIR* dir = opendir("/proc/self/task")) {
    while (dirent* e = readdir(dir)) {
      std::ifstream comm(std::string("/proc/self/task/") + e->d_name + "/comm");
      std::string name;
      if (std::getline(comm, name) && name == "lrodom-lidar-t") named = true;
    }
    closedir(dir);
  }
  EXPECT_TRUE(named);
  driver->stop();
  EXPECT_EQ(driver->stats().last_pps_status, 0);  // the capture's sensor had no PPS
  EXPECT_EQ(driver->stats().position_malformed, 0u);
}

// A descriptor that is readable but no socket (a pipe with a byte in it) fails every receive
// at once, for ever: each read must wait out its timeout rather than hand the thread straight
// back to spin, and count the failure.
TEST(UdpLidarSource, PersistentReceiveErrorWaitsOutTheTimeoutAndIsCounted) {
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  ASSERT_EQ(::write(pipe_fds[1], "x", 1), 1);
  UdpLidarSource source{UdpSocketSource(pipe_fds[0]), std::nullopt};
  std::array<ReceivedDatagram, 4> out{};
  std::array<LidarPort, 4> ports{};
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 3; ++i) {
    const LidarSourceRead r = source.read(out, ports, 100);
    EXPECT_EQ(r.status, LidarSourceStatus::kIdle);
    EXPECT_EQ(r.count, 0);
  }
  // Waiting can only make it later, never earlier: three timeouts at the least.
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(300));
  LidarSourceCounters counters;
  source.copy_counters(counters);
  EXPECT_EQ(counters.wait_errors, 3u);
  EXPECT_EQ(counters.data_socket.errors_bad_socket, 3u);  // ENOTSOCK
  ::close(pipe_fds[1]);
}

TEST(LidarDriverThread, BindFailureIsReportedWithTheEndpoint) {
  LidarScanRing ring = make_ring(1, 10);
  LidarDriverConfig config;
  config.data.bind_address = "192.0.2.1";  // TEST-NET-1: not an address of this host
  config.data.port = 2368;
  config.position.reset();
  std::string error;
  EXPECT_EQ(LidarDriverThread::open(config, ring, error), nullptr);
  EXPECT_NE(error.find("udp 192.0.2.1:2368"), std::string::npos) << error;
}

}  // namespace
}  // namespace lrodom::drivers::io
