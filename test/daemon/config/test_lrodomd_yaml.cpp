// config/lrodomd.yaml, the documented configuration, against the loader: it loads, it names every
// key the loader reads, and each value it gives is the loader's default (so the file documents
// the defaults rather than a second set of values). The sensors' extrinsics are required and
// have no default; the file's are an example.

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "daemon/config/yaml_map.hpp"
#include "test/daemon/config/config_text.hpp"

namespace lrodom::daemon {
namespace {

const std::string kDocumented = LRODOM_CONFIG_DIR "/lrodomd.yaml";

// Every scalar of a document by its key path ("odometry.lio.map.voxel_size_m"); list elements
// by index ("sensors.can[0].interface", "...max_sigma_mps[2]").
void leaves(const YAML::Node& n, const std::string& path, std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.as<std::string>();
      leaves(kv.second, path.empty() ? key : path + "." + key, out);
    }
  } else if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      leaves(n[i], path + "[" + std::to_string(i) + "]", out);
    }
  } else {
    out[path] = n.Scalar();
  }
}

std::map<std::string, std::string> leaves_of(const YAML::Node& n) {
  std::map<std::string, std::string> out;
  leaves(n, "", out);
  return out;
}

bool same_value(const std::string& a, const std::string& b) {
  const auto x = parse_number(a);
  const auto y = parse_number(b);
  if (x && y) return std::abs(*x - *y) <= 1e-9 * std::max(1.0, std::abs(*x));
  const auto i = parse_unsigned(a);
  const auto j = parse_unsigned(b);
  if (i && j) return *i == *j;
  return a == b;
}

TEST(LrodomdYaml, LoadsAndNamesEveryKeyTheLoaderReads) {
  const std::map<std::string, std::string> written = leaves_of(YAML::LoadFile(kDocumented));
  const std::map<std::string, std::string> resolved = leaves_of(load_config(kDocumented).resolved);
  for (const auto& [path, value] : resolved) {
    EXPECT_TRUE(written.contains(path)) << path << " (default " << value << ") is not documented";
  }
  EXPECT_EQ(written.size(), resolved.size());
}

TEST(LrodomdYaml, ItsValuesAreTheDefaults) {
  const std::map<std::string, std::string> written = leaves_of(YAML::LoadFile(kDocumented));
  // The simulator's file has the sensors' required keys only where it must (the extrinsics);
  // everything else there is written as its default too, except the run's own addresses.
  const std::string minimal = R"(sensors:
  lidar: {extrinsic: {translation: [0, 0, 0], rotation_wxyz: [1, 0, 0, 0]}}
  radar: {extrinsic: {translation: [0, 0, 0], rotation_wxyz: [1, 0, 0, 0]}}
  imu: {}
)";
  const std::map<std::string, std::string> defaults =
      leaves_of(parse_config(minimal, "minimal.yaml").resolved);
  std::size_t compared = 0;
  for (const auto& [path, value] : written) {
    if (path.find(".extrinsic.") != std::string::npos || path.starts_with("sensors.can")) continue;
    ASSERT_TRUE(defaults.contains(path)) << path;
    EXPECT_PRED2(same_value, value, defaults.at(path)) << path;
    ++compared;
  }
  EXPECT_GT(compared, 120u);
}

TEST(LrodomdYaml, BuildsTheOdometry) {
  const LrodomdConfig c = load_config(kDocumented);
  EXPECT_NO_THROW(core::OdometryPipeline(c.odometry, c.sensors.lidar.body_from_lidar,
                                         c.sensors.radar.body_from_radar));
}

}  // namespace
}  // namespace lrodom::daemon
