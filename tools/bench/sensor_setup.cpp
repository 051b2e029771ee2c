#include "tools/bench/sensor_setup.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace lrodom::bench {
namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::runtime_error(path_ + ": sensors." + key + ": " + what);
  }

  // The map at `key`, checked to hold only `allowed` keys.
  YAML::Node map(const YAML::Node& parent, const std::string& key,
                 std::initializer_list<std::string_view> allowed) const {
    const YAML::Node n = parent[leaf(key)];
    if (!n || !n.IsMap()) fail(key, "missing, or not a map");
    for (const auto& kv : n) {
      const std::string name = kv.first.as<std::string>();
      bool known = false;
      for (const std::string_view a : allowed) known = known || name == a;
      if (!known) fail(key + "." + name, "unknown key");
    }
    return n;
  }

  template <typename T>
  T value(const YAML::Node& parent, const std::string& key) const {
    const YAML::Node n = parent[leaf(key)];
    if (!n || !n.IsScalar()) fail(key, "missing, or not a value");
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(key, "'" + n.Scalar() + "' is not a valid value");
    }
  }

  double number(const YAML::Node& parent, const std::string& key, double lo, double hi) const {
    const double v = value<double>(parent, key);
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail(key, std::to_string(v) + " is outside [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    }
    return v;
  }

  // An integer in decimal or 0x hex (CAN ids are written in hex).
  std::uint64_t integer(const YAML::Node& parent, const std::string& key, std::uint64_t hi) const {
    const std::string text = value<std::string>(parent, key);
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
    if (text.empty() || text[0] == '-' || errno != 0 || *end != '\0') {
      fail(key, "'" + text + "' is not a non-negative integer");
    }
    if (v > hi) fail(key, text + " is above " + std::to_string(hi));
    return v;
  }

  Eigen::Isometry3d extrinsic(const YAML::Node& parent, const std::string& key) const {
    const YAML::Node e = map(parent, key, {"translation", "rotation_wxyz"});
    const auto vector = [&](const char* name, std::size_t size) {
      const YAML::Node n = e[name];
      if (!n || !n.IsSequence() || n.size() != size) {
        fail(key + "." + name, "needs " + std::to_string(size) + " numbers");
      }
      Eigen::VectorXd v(static_cast<Eigen::Index>(size));
      for (std::size_t i = 0; i < size; ++i) {
        const std::string element = key + "." + name + "[" + std::to_string(i) + "]";
        double x = 0.0;
        try {
          x = n[i].as<double>();
        } catch (const YAML::Exception&) {
          fail(element, "'" + n[i].Scalar() + "' is not a number");
        }
        if (!std::isfinite(x) || std::abs(x) > 1e4) fail(element, "must be finite, within 10 km");
        v(static_cast<Eigen::Index>(i)) = x;
      }
      return v;
    };
    const Eigen::VectorXd t = vector("translation", 3);
    const Eigen::VectorXd q = vector("rotation_wxyz", 4);
    if (std::abs(q.norm() - 1.0) > 1e-3) fail(key + ".rotation_wxyz", "is not a unit quaternion");
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
    out.translation() = t;
    return out;
  }

  std::string text(const YAML::Node& parent, const std::string& key,
                   std::initializer_list<std::string_view> allowed) const {
    const std::string v = value<std::string>(parent, key);
    for (const std::string_view a : allowed) {
      if (v == a) return v;
    }
    std::string list;
    for (const std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    fail(key, "'" + v + "' is not one of " + list);
  }

 private:
  // The last component of a dotted key path (the parent node is already the path's head).
  static std::string leaf(const std::string& key) {
    const auto dot = key.rfind('.');
    return dot == std::string::npos ? key : key.substr(dot + 1);
  }
  std::string path_;
};

core::LidarModel lidar_model(const std::string& name) {
  if (name == "vlp16") return core::LidarModel::kVlp16;
  if (name == "puck_hires") return core::LidarModel::kPuckHiRes;
  if (name == "hdl32e") return core::LidarModel::kHdl32e;
  return core::LidarModel::kVlp32c;
}

}  // namespace

SensorSetup load_sensor_setup(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const Reader r(path);
  if (!root.IsMap() || !root["sensors"]) {
    throw std::runtime_error(path + ": no 'sensors:' section");
  }
  const YAML::Node sensors = root["sensors"];
  SensorSetup out;

  const YAML::Node lidar = r.map(sensors, "lidar",
                                 {"model", "return_mode", "source_address", "data_port",
                                  "position_port", "rpm", "cut_azimuth_deg", "extrinsic"});
  out.replay.lidar.model =
      lidar_model(r.text(lidar, "lidar.model", {"vlp16", "puck_hires", "hdl32e", "vlp32c"}));
  r.text(lidar, "lidar.return_mode", {"strongest", "last", "dual"});
  out.replay.lidar_port = static_cast<std::uint16_t>(r.integer(lidar, "lidar.data_port", 65535));
  out.replay.lidar.cut_azimuth_deg = r.number(lidar, "lidar.cut_azimuth_deg", 0.0, 360.0);
  out.body_from_lidar = r.extrinsic(lidar, "lidar.extrinsic");

  const YAML::Node radar =
      r.map(sensors, "radar",
            {"type", "interface", "layout", "base_id", "cycle_rate_hz", "latency_ms", "extrinsic"});
  r.text(radar, "radar.type", {"smartmicro"});
  r.text(radar, "radar.layout", {"v5"});
  out.replay.can_interface = r.value<std::string>(radar, "radar.interface");
  out.replay.radar.base_id = static_cast<std::uint32_t>(r.integer(radar, "radar.base_id", 0x7FF));
  out.replay.radar.latency_ns =
      static_cast<core::TimeNs>(std::llround(1e6 * r.number(radar, "radar.latency_ms", 0, 1000)));
  out.body_from_radar = r.extrinsic(radar, "radar.extrinsic");

  const YAML::Node imu = r.map(
      sensors, "imu",
      {"type", "interface", "rate_hz", "sends_sample_time", "ids", "latency_ms", "extrinsic"});
  r.text(imu, "imu.type", {"xsens-mti"});
  if (r.value<std::string>(imu, "imu.interface") != out.replay.can_interface) {
    r.fail("imu.interface", "the replay reads one CAN bus: it must be the radar's");
  }
  out.replay.imu.sensor_sends_sample_time = r.value<bool>(imu, "imu.sends_sample_time");
  out.replay.imu.latency_ns =
      static_cast<core::TimeNs>(std::llround(1e6 * r.number(imu, "imu.latency_ms", 0, 1000)));
  const YAML::Node ids = r.map(imu, "imu.ids",
                               {"error", "sample_time", "group_counter", "status_word",
                                "quaternion", "rate_of_turn", "acceleration"});
  drivers::xsens::MtiCanIds& id = out.replay.imu.ids;
  for (const auto& [name, field] :
       {std::pair{"sample_time", &id.sample_time}, std::pair{"group_counter", &id.group_counter},
        std::pair{"status_word", &id.status_word}, std::pair{"quaternion", &id.quaternion},
        std::pair{"rate_of_turn", &id.rate_of_turn}, std::pair{"acceleration", &id.acceleration},
        std::pair{"error", &id.error}}) {
    if (ids[name]) {
      *field =
          static_cast<std::uint32_t>(r.integer(ids, std::string("imu.ids.") + name, 0x1FFFFFFF));
    }
  }
  if (!r.extrinsic(imu, "imu.extrinsic").isApprox(Eigen::Isometry3d::Identity(), 1e-9)) {
    r.fail("imu.extrinsic", "must be the identity: the odometry's body frame is the IMU's");
  }
  // `can:` lists the buses and their bit rates; the replay needs only the interface's name.
  if (sensors["can"] && !sensors["can"].IsSequence()) r.fail("can", "must be a list");
  for (const auto& kv : sensors) {
    const std::string name = kv.first.as<std::string>();
    if (name != "lidar" && name != "radar" && name != "imu" && name != "can") {
      r.fail(name, "unknown key");
    }
  }
  return out;
}

SensorSetup sensor_setup_of(const sim::Scenario& s) {
  SensorSetup out;
  out.replay.lidar.model = core::LidarModel::kVlp16;
  out.replay.lidar_port = s.lidar.data_destination.port;
  out.replay.can_interface = s.can_interface;
  out.replay.radar.base_id = s.radar.config.base_id;
  out.replay.radar.latency_ns = s.radar.config.frame_ready_delay_ns;
  out.replay.imu.latency_ns = s.imu.frame_ready_delay_ns;
  drivers::xsens::MtiCanIds& ids = out.replay.imu.ids;
  ids.sample_time = s.imu.sample_time_id;
  ids.group_counter = s.imu.group_counter_id;
  ids.status_word = s.imu.status_word_id;
  ids.quaternion = s.imu.quaternion_id;
  ids.rate_of_turn = s.imu.rate_of_turn_id;
  ids.acceleration = s.imu.acceleration_id;
  out.body_from_lidar = s.lidar.body_from_lidar;
  out.body_from_radar = s.radar.config.radar_in_body;
  return out;
}

}  // namespace lrodom::bench
