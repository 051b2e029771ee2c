#pragma once
// Builds Velodyne data packets byte by byte from the wire layout in the sensors' manuals, for
// tests whose truth is the generator's own parameters (head speed, start azimuth, distances).

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace lrodom::test {

struct SyntheticBlock {
  std::uint16_t azimuth_cdeg = 0;
  std::array<std::uint16_t, 32> distance{};
  std::array<std::uint8_t, 32> reflectivity{};
};

inline std::vector<std::uint8_t> encode_data_packet(const std::array<SyntheticBlock, 12>& blocks,
                                                    std::uint32_t timestamp_us,
                                                    std::uint8_t return_mode,
                                                    std::uint8_t product_id) {
  std::vector<std::uint8_t> out;
  out.reserve(1206);
  auto put16 = [&](std::uint16_t v) {
    out.push_back(static_cast<std::uint8_t>(v & 0xFF));
    out.push_back(static_cast<std::uint8_t>(v >> 8));
  };
  for (const auto& b : blocks) {
    out.push_back(0xFF);
    out.push_back(0xEE);
    put16(b.azimuth_cdeg);
    for (int k = 0; k < 32; ++k) {
      put16(b.distance[k]);
      out.push_back(b.reflectivity[k]);
    }
  }
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(timestamp_us >> (8 * i)));
  out.push_back(return_mode);
  out.push_back(product_id);
  return out;
}

// A VLP-16 spinning at a constant speed, strongest return, every record at `distance_raw`.
struct Vlp16Stream {
  double start_azimuth_deg = 90.0;
  double rpm = 600.0;
  std::uint32_t start_us = 1'000'000;  // sensor top-of-hour clock at the first firing
  std::uint16_t distance_raw = 5000;   // 10 m
  std::uint8_t return_mode = 0x37;

  static constexpr double kBlockUs = 110.592;
  static constexpr double kPacketUs = 12 * kBlockUs;

  double deg_per_us() const { return rpm * 360.0 / 60e6; }

  // Packet n of the stream: block azimuths from the head speed at each block's first firing.
  std::vector<std::uint8_t> packet(int n) const {
    std::array<SyntheticBlock, 12> blocks{};
    const double t0 = n * kPacketUs;
    for (int b = 0; b < 12; ++b) {
      const double az = start_azimuth_deg + deg_per_us() * (t0 + b * kBlockUs);
      blocks[b].azimuth_cdeg =
          static_cast<std::uint16_t>(static_cast<long>(std::lround(az * 100.0)) % 36000);
      blocks[b].distance.fill(distance_raw);
      blocks[b].reflectivity.fill(static_cast<std::uint8_t>(b + 1));
    }
    return encode_data_packet(blocks, timestamp_us(n), return_mode, 0x22);
  }

  // The sensor's clock counts microseconds past the hour and wraps at the hour.
  std::uint32_t timestamp_us(int n) const {
    return static_cast<std::uint32_t>(std::llround(start_us + n * kPacketUs) % 3'600'000'000LL);
  }

  // Host receive time of packet n when the sensor clock's hour starts at `hour_start_ns`: the
  // packet leaves after its last firing and spends `latency_us` on the way.
  std::int64_t receive_ns(int n, std::int64_t hour_start_ns, double latency_us = 500.0) const {
    return hour_start_ns + std::llround((start_us + (n + 1) * kPacketUs + latency_us) * 1000.0);
  }

  // Packets per revolution.
  double packets_per_turn() const { return 60e6 / rpm / kPacketUs; }
};

}  // namespace lrodom::test
