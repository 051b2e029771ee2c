// The real capture (test/data/README.md) through the capture reader and the Velodyne driver.
// Its product id says HDL-32E, but its cadence (one packet per 1327 us, the VLP-16's 24 x
// 55.296 us) and its records (each of the 16 lasers fired twice per block) are a VLP-16's; it
// is decoded both ways and each must hold together.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "drivers/capture/pcap_udp_reader.hpp"
#include "drivers/velodyne/packet_decoder.hpp"
#include "drivers/velodyne/scan_assembler.hpp"

namespace lrodom::drivers::velodyne {
namespace {

using core::LidarScan;
using core::TimeNs;

struct Captured {
  std::vector<std::vector<std::uint8_t>> data;
  std::vector<TimeNs> data_times;
  std::vector<std::vector<std::uint8_t>> position;
};

Captured read_capture() {
  Captured c;
  const std::array<std::uint16_t, 2> ports = {kDefaultDataPort, kDefaultPositionPort};
  std::string error;
  auto reader =
      capture::PcapUdpReader::open("test/data/hdl32e_real_capture.pcap", ports, error);
  EXPECT_NE(reader, nullptr) << error;
  if (!reader) return c;
  capture::CapturedDatagram d;
  while (reader->next(d) == capture::ReadStatus::kDatagram) {
    std::vector<std::uint8_t> bytes(d.payload.begin(), d.payload.end());
    if (d.dst_port == kDefaultDataPort) {
      c.data.push_back(std::move(bytes));
      c.data_times.push_back(d.capture_time_ns);
    } else {
      c.position.push_back(std::move(bytes));
    }
  }
  return c;
}

class KeepAll : public ScanSink {
 public:
  LidarScan* begin_scan() noexcept override { return &working_; }
  void publish_scan() noexcept override {
    scans.push_back(std::make_unique<LidarScan>(working_.size()));
    scans.back()->copy_from(working_);
  }
  std::vector<std::unique_ptr<LidarScan>> scans;

 private:
  LidarScan working_{ScanAssembler::worst_case_points(core::LidarModel::kUnknown)};
};

void check_scans_hold_together(const std::vector<std::unique_ptr<LidarScan>>& scans,
                               int cut_cdeg) {
  for (const auto& scan : scans) {
    int prev = -1;
    for (std::size_t i = 0; i < scan->size(); ++i) {
      const core::LidarPoint& p = scan->points()[i];
      const double r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      EXPECT_GT(r, 0.0);
      EXPECT_LT(r, 131.0);  // 65535 x 2 mm
      // Azimuth never steps back within a revolution (these models have no beam offsets).
      const int past_cut = (p.azimuth_cdeg - cut_cdeg + 36000) % 36000;
      EXPECT_GE(past_cut, prev) << "scan " << scan->sequence << " point " << i;
      prev = past_cut;
      if (i > 0) {
        EXPECT_GE(p.time_offset_ns, scan->points()[i - 1].time_offset_ns);
      }
    }
  }
}

TEST(VelodyneRealCapture, AllPacketsDecodeWithTheirTimesInsideThePacketSpan) {
  const Captured c = read_capture();
  ASSERT_EQ(c.data.size(), 84u);
  for (auto model : {core::LidarModel::kHdl32e, core::LidarModel::kVlp16}) {
    SCOPED_TRACE(std::string(core::to_string(model)));
    const ModelSpec& spec = *find_model_spec(model);
    const double span_ns = packet_duration_us(spec, core::ReturnMode::kStrongest) * 1000.0;
    std::size_t returns = 0;
    for (const auto& bytes : c.data) {
      DataPacket p{};
      ASSERT_EQ(parse_data_packet(bytes, p), PacketStatus::kOk);
      EXPECT_EQ(p.product_id, kProductHdl32e);
      DecodedPacket d;
      decode_returns(p, spec, core::ReturnMode::kStrongest, d);
      EXPECT_EQ(d.count + d.invalid_returns, 384u);
      for (std::size_t i = 0; i < d.count; ++i) {
        EXPECT_LT(d.returns[i].time_offset_ns, span_ns);
      }
      returns += d.count;
    }
    // 12677 of the 32256 records (39.3 percent, open sky) have distance 0: counted by a separate
    // Python reading of the pcap bytes, not by this decoder.
    EXPECT_EQ(returns + 12677u, 84u * 384u);
  }
}

TEST(VelodyneRealCapture, AsTheProductIdSaysHdl32e) {
  const Captured c = read_capture();
  KeepAll sink;
  ScanAssembler assembler({}, sink);
  for (std::size_t i = 0; i < c.data.size(); ++i) {
    EXPECT_EQ(assembler.add_packet(c.data[i], c.data_times[i]), PacketStatus::kOk);
  }
  assembler.flush();
  EXPECT_EQ(assembler.stats().data_packets, 84u);
  EXPECT_EQ(assembler.model(), core::LidarModel::kHdl32e);
  EXPECT_EQ(assembler.return_mode(), core::ReturnMode::kStrongest);
  // Read as an HDL-32E (553 us per packet) the 1327 us cadence looks like a loss after every
  // packet: counted, never merged into longer scans.
  EXPECT_EQ(assembler.stats().gaps, 83u);
  check_scans_hold_together(sink.scans, 0);
}

TEST(VelodyneRealCapture, AsTheVlp16ItIs) {
  const Captured c = read_capture();
  ScanAssemblerConfig config;
  config.model = core::LidarModel::kVlp16;
  KeepAll sink;
  ScanAssembler assembler(config, sink);
  for (std::size_t i = 0; i < c.data.size(); ++i) assembler.add_packet(c.data[i], c.data_times[i]);
  assembler.flush();
  const ScanAssemblerStats& s = assembler.stats();
  EXPECT_EQ(s.data_packets, 84u);
  EXPECT_EQ(s.product_mismatch, 84u);
  EXPECT_EQ(s.gaps, 0u);
  EXPECT_EQ(s.invalid_returns, 12677u);
  // Block azimuths run from 250.35 deg through 0 to 290.80 deg: one cut, two partial scans.
  ASSERT_EQ(sink.scans.size(), 2u);
  EXPECT_TRUE(sink.scans[0]->partial);
  EXPECT_TRUE(sink.scans[1]->partial);
  EXPECT_EQ(sink.scans[0]->size() + sink.scans[1]->size(), 84u * 384u - 12677u);
  check_scans_hold_together(sink.scans, 0);
  // Sensor time: 332917037 us past the hour in the first packet, captured at 18:36:57.38 (no
  // PPS: the sensor clock runs free). The nearest such time is 19:05:32.92 (28.6 min ahead),
  // not 18:05:32.92 (31.4 min behind).
  const TimeNs capture_hour = c.data_times[0] / core::kNsPerHour * core::kNsPerHour;
  EXPECT_EQ(sink.scans[0]->start_ns, capture_hour + core::kNsPerHour + 332'917'037'000LL);
  // The whole capture spans 84 packets of 1327.104 us.
  const TimeNs span = sink.scans[1]->end_ns - sink.scans[0]->start_ns;
  EXPECT_GT(span, 83 * 1'327'000);
  EXPECT_LT(span, 84 * 1'327'200);
}

TEST(VelodyneRealCapture, PositionPacketsCarryTimeAndPpsState) {
  const Captured c = read_capture();
  ASSERT_EQ(c.position.size(), 16u);
  std::uint32_t prev = 0;
  for (const auto& bytes : c.position) {
    PositionPacket p{};
    ASSERT_EQ(parse_position_packet(bytes, p), PacketStatus::kOk);
    EXPECT_EQ(p.pps(), PpsStatus::kAbsent);
    EXPECT_EQ(p.nmea_length, 0u);  // no GPS connected
    // Same sensor clock as the data packets (332.917 s .. 333.028 s past the hour).
    EXPECT_GT(p.timestamp_us, 332'900'000u);
    EXPECT_LT(p.timestamp_us, 333'100'000u);
    EXPECT_GT(p.timestamp_us, prev);
    prev = p.timestamp_us;
  }
}

}  // namespace
}  // namespace lrodom::drivers::velodyne
