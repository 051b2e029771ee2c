#include "tools/sim/scenario/materials.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <string>
#include <vector>

namespace lrodom::sim {
namespace {

Material make(std::uint8_t reflectivity, float rcs_dbsm, float pass = 0.0f) {
  return Material{reflectivity, rcs_dbsm, pass};
}

// A float default as the double its shortest text means (0.45f as 0.45, not 0.449999988), so
// that the resolved scenario shows the number the table was written with.
double as_written(float v) {
  std::array<char, 32> buf{};
  const auto result = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return *parse_number(std::string(buf.data(), result.ptr));
}

Material read_one(YamlMap m, const Material& fallback) {
  Material out;
  out.lidar_reflectivity = static_cast<std::uint8_t>(
      m.integer("lidar_reflectivity", fallback.lidar_reflectivity, 0, 255));
  out.radar_rcs_dbsm = static_cast<float>(
      m.number("radar_rcs_dbsm", as_written(fallback.radar_rcs_dbsm), between(-60, 60, "dBsm")));
  out.lidar_pass_probability = static_cast<float>(
      m.number("lidar_pass_probability", as_written(fallback.lidar_pass_probability),
               Range{0.0, 1.0, false, true}));
  m.finish();
  return out;
}

}  // namespace

const MaterialTable& builtin_materials() {
  // Reflectivity on the VLP-16's calibrated scale (about the diffuse albedo in percent), RCS per
  // radar scatterer, pass probability for foliage. Dark asphalt and glass return little light;
  // car bodies and metal poles are strong radar reflectors; foliage lets about half the rays
  // through and is weak for the radar.
  static const MaterialTable table{
      {"asphalt", make(18, -15.0f)},
      {"concrete", make(40, -5.0f)},
      {"kerb_stone", make(45, -5.0f)},
      {"building_facade", make(55, 10.0f)},
      {"glass", make(8, 5.0f)},
      {"car", make(50, 15.0f)},
      {"metal", make(70, 15.0f)},
      {"pole_metal", make(65, 10.0f)},
      {"wood", make(35, -8.0f)},
      {"tree_bark", make(25, -5.0f)},
      {"foliage", make(30, -12.0f, 0.45f)},
      {"grass", make(35, -18.0f)},
      {"pedestrian", make(30, -2.0f)},
  };
  return table;
}

MaterialTable read_materials(YamlMap materials) {
  MaterialTable table;
  const MaterialTable& builtins = builtin_materials();
  std::vector<std::string> names = materials.keys();
  for (const auto& [name, material] : builtins) {
    if (!materials.has(name)) names.push_back(name);
  }
  for (const std::string& name : names) {
    const auto builtin = builtins.find(name);
    const Material fallback = builtin != builtins.end() ? builtin->second : Material{};
    table[name] = read_one(materials.map(name), fallback);
  }
  materials.finish();
  return table;
}

Material read_material(YamlMap& owner, const MaterialTable& table, const char* key,
                       const char* fallback) {
  const std::string name = owner.text(key, fallback);
  const auto found = table.find(name);
  if (found != table.end()) return found->second;
  std::string known;
  for (const auto& entry : table) known += (known.empty() ? "" : ", ") + entry.first;
  owner.fail(owner.path_of(key), name + " is not allowed (a material: " + known + ")");
}

}  // namespace lrodom::sim
