#include "daemon/config/sensors_config.hpp"

#include <arpa/inet.h>

#include <cmath>

#include "daemon/config/extrinsic.hpp"
#include "daemon/config/yaml_map.hpp"

namespace lrodom::daemon {
namespace {

// An IPv4 address in dotted decimal, host byte order.
std::uint32_t ipv4(YamlMap& m, std::string_view key, std::string_view fallback) {
  const std::string text = m.text(key, fallback);
  in_addr a{};
  if (inet_pton(AF_INET, text.c_str(), &a) != 1) {
    m.fail(m.path_of(key), text + " is not allowed (an IPv4 address such as 192.168.1.201)");
  }
  return ntohl(a.s_addr);
}

std::uint16_t udp_port(YamlMap& m, std::string_view key, std::uint16_t fallback) {
  return static_cast<std::uint16_t>(m.integer(key, fallback, 1, 65535));
}

core::TimeNs milliseconds(YamlMap& m, std::string_view key, core::TimeNs fallback_ns = 0) {
  return static_cast<core::TimeNs>(std::llround(
      1e6 * m.number(key, 1e-6 * static_cast<double>(fallback_ns), between(0.0, 1000.0, "ms"))));
}

// A network interface name as the kernel takes it: 1..15 characters (IFNAMSIZ), printable, no
// '/', ':' or blank.
std::string interface_name(YamlMap& m, std::string_view key, std::string_view fallback) {
  const std::string name = m.text(key, fallback);
  bool ok = !name.empty() && name.size() <= 15 && name != "." && name != "..";
  for (const char c : name) ok = ok && c != '/' && c != ':' && c > ' ' && c < 0x7F;
  if (!ok) {
    m.fail(m.path_of(key), "'" + name + "' is not allowed (a network interface name, 1..15 " +
                               "characters, no '/', ':' or blank)");
  }
  return name;
}

LidarSensorConfig read_lidar(YamlMap m) {
  LidarSensorConfig c;
  c.model = m.enumeration("model", c.model, core::kLidarModelNames);
  c.return_mode = m.enumeration("return_mode", c.return_mode, core::kReturnModeNames);
  c.source_address = ipv4(m, "source_address", "0.0.0.0");
  c.data_port = udp_port(m, "data_port", c.data_port);
  c.position_port = udp_port(m, "position_port", c.position_port);
  if (c.position_port == c.data_port) {
    m.fail(m.path_of("position_port"), std::to_string(c.position_port) +
                                           " is not allowed (a port other than data_port)");
  }
  // The Velodyne's motor runs at 300..1200 rpm.
  c.rpm = m.number("rpm", c.rpm, between(300.0, 1200.0, "rpm"));
  c.cut_azimuth_deg = m.number("cut_azimuth_deg", c.cut_azimuth_deg,
                               Range{0.0, 360.0, false, true, "deg"});
  c.clock = m.enumeration("clock", c.clock, kLidarClockNames);
  c.bind_address = m.text("bind_address", c.bind_address);
  in_addr a{};
  if (inet_pton(AF_INET, c.bind_address.c_str(), &a) != 1) {
    m.fail(m.path_of("bind_address"),
           c.bind_address + " is not allowed (a local IPv4 address, 0.0.0.0 for all)");
  }
  c.receive_buffer_bytes = static_cast<std::uint32_t>(
      m.integer("receive_buffer_bytes", c.receive_buffer_bytes, 0, 1U << 30));
  c.body_from_lidar = read_extrinsic(m, "extrinsic");
  m.finish();
  return c;
}

CanBusConfig read_bus(YamlMap m) {
  CanBusConfig c;
  c.interface = interface_name(m, "interface", "can0");
  // ISO 11898's classic range: 10 kbit/s to 1 Mbit/s.
  c.bit_rate = static_cast<std::uint32_t>(m.integer("bit_rate", c.bit_rate, 10'000, 1'000'000));
  m.finish();
  return c;
}

RadarSensorConfig read_radar(YamlMap m) {
  RadarSensorConfig c;
  m.choice("type", 0, {"smartmicro"});
  m.choice("layout", 0, {"v5"});
  c.interface = interface_name(m, "interface", c.interface);
  // The header and up to 128 targets' ids follow it within the 11-bit range.
  c.base_id = static_cast<std::uint32_t>(m.integer("base_id", c.base_id, 0, 0x7FF - 128, true));
  c.cycle_rate_hz = m.number("cycle_rate_hz", c.cycle_rate_hz, between(1.0, 100.0, "Hz"));
  c.latency_ns = milliseconds(m, "latency_ms");
  c.scan_lead_ns = milliseconds(m, "scan_lead_ms", c.scan_lead_ns);
  c.body_from_radar = read_extrinsic(m, "extrinsic");
  m.finish();
  return c;
}

ImuSensorConfig read_imu(YamlMap m) {
  ImuSensorConfig c;
  m.choice("type", 0, {"xsens-mti"});
  c.interface = interface_name(m, "interface", c.interface);
  c.rate_hz = m.number("rate_hz", c.rate_hz, between(50.0, 2000.0, "Hz"));
  c.sends_sample_time = m.boolean("sends_sample_time", c.sends_sample_time);
  YamlMap ids = m.map("ids");
  drivers::xsens::MtiCanIds& id = c.ids;
  for (const auto& [name, field] :
       {std::pair{"error", &id.error}, std::pair{"sample_time", &id.sample_time},
        std::pair{"group_counter", &id.group_counter}, std::pair{"status_word", &id.status_word},
        std::pair{"quaternion", &id.quaternion}, std::pair{"rate_of_turn", &id.rate_of_turn},
        std::pair{"acceleration", &id.acceleration}}) {
    *field = static_cast<std::uint32_t>(ids.integer(name, *field, 0, 0x7FF, true));
  }
  ids.finish();
  c.latency_ns = milliseconds(m, "latency_ms");
  // The odometry's body frame is the IMU's, so its extrinsic can only be the identity; the key
  // is accepted so that a file states it.
  if (!read_extrinsic(m, "extrinsic", Eigen::Isometry3d::Identity())
           .isApprox(Eigen::Isometry3d::Identity(), 1e-9)) {
    m.fail(m.path_of("extrinsic"),
           "is not allowed (the identity only: the odometry's body frame is the IMU's)");
  }
  m.finish();
  return c;
}

}  // namespace

std::size_t SensorsConfig::bus_of(const std::string& interface) const {
  for (std::size_t i = 0; i < can.size(); ++i) {
    if (can[i].interface == interface) return i;
  }
  return can.size();
}

SensorsConfig read_sensors(YamlMap& sensors) {
  SensorsConfig c;
  c.lidar = read_lidar(sensors.map("lidar"));
  c.radar = read_radar(sensors.map("radar"));
  c.imu = read_imu(sensors.map("imu"));
  c.can.clear();
  if (sensors.has("can")) {
    for (YamlMap& bus : sensors.maps("can")) c.can.push_back(read_bus(bus));
    for (std::size_t i = 0; i < c.can.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (c.can[j].interface == c.can[i].interface) {
          sensors.fail(sensors.path_of("can") + "[" + std::to_string(i) + "].interface",
                       c.can[i].interface + " is not allowed (listed twice)");
        }
      }
    }
    for (const auto& [key, interface] : {std::pair{"radar.interface", c.radar.interface},
                                         std::pair{"imu.interface", c.imu.interface}}) {
      if (c.bus_of(interface) == c.can.size()) {
        sensors.fail(sensors.path_of(key),
                     interface + " is not allowed (one of the buses listed under can)");
      }
    }
  } else {
    // Without a list, the sensors' buses at the 1 Mbit/s both sensors default to.
    c.can.push_back(CanBusConfig{c.radar.interface, 1'000'000});
    if (c.imu.interface != c.radar.interface) {
      c.can.push_back(CanBusConfig{c.imu.interface, 1'000'000});
    }
  }
  sensors.finish();
  return c;
}

}  // namespace lrodom::daemon
