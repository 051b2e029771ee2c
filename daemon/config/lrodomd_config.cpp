#include "daemon/config/lrodomd_config.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "daemon/config/config_error.hpp"
#include "daemon/config/odometry_config.hpp"
#include "daemon/config/yaml_map.hpp"

namespace lrodom::daemon {
namespace {

LrodomdConfig read_document(YAML::Node root, const std::string& name) {
  if (root.IsNull()) throw ConfigError(name + ": the file is empty (it needs a sensors: section)");
  YamlMap top(root, name, "");
  if (!top.has("sensors")) top.fail("sensors", "is missing (required)");
  LrodomdConfig c;
  YamlMap sensors = top.map("sensors");
  c.sensors = read_sensors(sensors);
  YamlMap odometry = top.map("odometry");
  c.odometry = read_odometry(odometry);
  // A lead at or past the radar's age limit leaves every scan without a radar cycle.
  if (c.sensors.radar.scan_lead_ns >= c.odometry.max_radar_age_ns) {
    sensors.fail("sensors.radar.scan_lead_ms",
                 std::to_string(c.sensors.radar.scan_lead_ns / 1'000'000) +
                     " ms is not allowed (below odometry.max_radar_age_s, " +
                     std::to_string(c.odometry.max_radar_age_ns / 1'000'000) +
                     " ms: a scan would never find a radar cycle recent enough)");
  }
  YamlMap runtime = top.map("runtime");
  c.runtime = read_runtime(runtime);
  YamlMap logging = top.map("logging");
  c.logging = read_logging(logging);
  YamlMap dds = top.map("dds");
  c.dds = read_dds(dds);
  top.finish();
  c.resolved = root;
  return c;
}

}  // namespace

LrodomdConfig parse_config(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's mark is 0-based; editors count from 1.
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ":" +
                      std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  return read_document(root, name);
}

LrodomdConfig load_config(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(path + ": is a directory");
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot be read (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": read failed");
  return parse_config(text.str(), path);
}

}  // namespace lrodom::daemon
