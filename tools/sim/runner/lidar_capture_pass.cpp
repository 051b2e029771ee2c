#include "tools/sim/runner/lidar_capture_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>

#include "tools/sim/runner/nmea_rmc.hpp"
#include "tools/sim/runner/paced_clock.hpp"
#include "tools/sim/runner/scan_labels.hpp"
#include "tools/sim/runner/text_output.hpp"
#include "tools/sim/wire/pcap_writer.hpp"
#include "tools/sim/wire/vlp16_encoder.hpp"

namespace lrodom::sim {
namespace {

// The VLP-16's position packet status byte: 2 = PPS locked, 0 = no PPS.
constexpr std::uint8_t kPpsLocked = 2;
constexpr std::uint8_t kPpsAbsent = 0;

// Time a frame of `payload` UDP bytes occupies a 100 Mbit/s link: Ethernet, IPv4 and UDP headers,
// the frame check sequence, preamble and inter-frame gap, at 10 ns per bit.
core::TimeNs wire_time_ns(std::size_t payload) {
  const std::size_t bytes = payload + kEthernetHeaderSize + kIpv4HeaderSize + kUdpHeaderSize +
                            4 /* FCS */ + 8 /* preamble */ + 12 /* gap */;
  return static_cast<core::TimeNs>(bytes) * 8 * 10;
}

// Turns send times into capture times (see the header).
class CaptureClock {
 public:
  CaptureClock(const LidarSetup& setup, std::uint64_t seed)
      : latency_ns_(setup.latency_ns), jitter_ns_(setup.jitter_ns), rng_(seed) {}

  core::TimeNs capture(core::TimeNs send_ns, std::size_t payload) {
    const double jitter = std::abs(normal_(rng_)) * static_cast<double>(jitter_ns_);
    const core::TimeNs arrival = send_ns + latency_ns_ + std::llround(jitter);
    const core::TimeNs t = std::max(arrival, link_free_);
    link_free_ = t + wire_time_ns(payload);
    return t;
  }

 private:
  core::TimeNs latency_ns_;
  core::TimeNs jitter_ns_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  core::TimeNs link_free_ = INT64_MIN;
};

bool deleted(const LidarSetup& setup, core::TimeNs t) {
  return std::any_of(setup.deleted.begin(), setup.deleted.end(),
                     [t](const TimeWindow& w) { return w.contains(t); });
}

std::uint32_t microseconds_past_hour(core::TimeNs sensor_ns) {
  const core::TimeNs r = sensor_ns % core::kNsPerHour;
  return static_cast<std::uint32_t>((r < 0 ? r + core::kNsPerHour : r) / core::kNsPerUs);
}

}  // namespace

LidarPassSummary write_lidar_capture(const Scenario& scenario, const std::string& pcap_path,
                                     const std::string& labels_dir) {
  const LidarSetup& setup = scenario.lidar;
  std::string error;
  std::optional<PcapWriter> pcap = PcapWriter::open(pcap_path, error);
  if (!pcap) throw std::runtime_error(error);
  TextOutput scan_file(labels_dir + "/lidar_scans.csv");
  const Eigen::Isometry3d radar_from_lidar =
      scenario.radar.config.radar_in_body.inverse() * setup.body_from_lidar;
  ScanLabeler labels(scan_file, radar_from_lidar, scenario.radar.config.azimuth_half_fov_rad);

  LidarSimulator lidar(scenario.world, scenario.trajectory, setup.body_from_lidar, setup.sim,
                       LidarScene{&scenario.objects, &scenario.smoke});
  // The capture's jitter has a stream of its own, so that switching position packets or the
  // deletion window on or off leaves the LiDAR's own draws unchanged.
  CaptureClock capture(setup, setup.sim.seed ^ 0x6361'7074'7572'6531ull);
  PacedClock position_clock(setup.sim.clock, core::kNsPerSec, scenario.start_ns);
  const GeoReference geo{setup.reference_latitude_deg, setup.reference_longitude_deg};

  LidarPassSummary summary;
  Vlp16DataPacket packet{};
  Vlp16PositionPacket position{};
  std::array<RayTruth, kVlp16RecordsPerPacket> truth{};
  const auto fail = [&]() { throw std::runtime_error(std::string(pcap->error())); };

  for (;;) {
    const bool data_left = lidar.next_packet_time() < scenario.end_ns;
    const core::TimeNs data_send = data_left ? lidar.next_send_time() : INT64_MAX;
    const core::TimeNs position_send =
        setup.position_packets && position_clock.true_time() < scenario.end_ns
            ? position_clock.true_time()
            : INT64_MAX;
    if (data_send == INT64_MAX && position_send == INT64_MAX) break;
    if (position_send < data_send) {
      const core::TimeNs sensor = position_clock.sensor_time();
      const BodyState body = scenario.trajectory.state(position_send);
      // The fix's time is the second the sensor's clock is at, which is UTC when PPS locks it
      // (the loader requires a zero offset and drift with gps).
      const std::string nmea =
          setup.gps ? nmea_rmc(sensor, body.position, body.velocity, geo) : std::string();
      if (!encode_vlp16_position_packet(microseconds_past_hour(sensor),
                                        setup.gps ? kPpsLocked : kPpsAbsent, nmea, position)) {
        throw std::logic_error("GPRMC sentence longer than a position packet holds: " + nmea);
      }
      if (!deleted(setup, position_send)) {
        if (!pcap->write_udp(capture.capture(position_send, position.size()), setup.source,
                             setup.position_destination, setup.mac, position)) {
          fail();
        }
        ++summary.position_packets;
      }
      position_clock.advance();
      continue;
    }
    core::TimeNs send = 0;
    const LidarPacketInfo info = lidar.next_packet(packet, send, truth);
    const bool drop = deleted(setup, info.first_firing_ns);
    labels.add_packet(lidar, truth, drop);
    summary.rays += kVlp16RecordsPerPacket;
    if (drop) {
      ++summary.deleted_packets;
      continue;
    }
    if (!pcap->write_udp(capture.capture(send, packet.size()), setup.source, setup.data_destination,
                         setup.mac, packet)) {
      fail();
    }
    ++summary.data_packets;
  }
  labels.finish();
  if (!pcap->close()) fail();
  scan_file.close();
  summary.scans = labels.scans();
  summary.degraded_scans = labels.degraded_scans();
  summary.sim = lidar.stats();
  return summary;
}

}  // namespace lrodom::sim
