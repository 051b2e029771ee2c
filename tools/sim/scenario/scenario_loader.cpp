#include "tools/sim/scenario/scenario_loader.hpp"

#include <cmath>
#include <filesystem>
#include <utility>

#include "tools/sim/scenario/materials.hpp"
#include "tools/sim/scenario/scenario_file.hpp"
#include "tools/sim/scenario/scene_builder.hpp"
#include "tools/sim/scenario/sensor_builder.hpp"
#include "tools/sim/scenario/world_builder.hpp"
#include "tools/sim/scenario/scenario_yaml.hpp"

namespace lrodom::sim {
namespace {

// 2026-06-01 08:00:00 UTC: a fixed date, so that runs are repeatable and clearly simulated.
constexpr std::uint64_t kDefaultStartUnixS = 1'780'300'800;

void read_output(YamlMap o, Scenario& s) {
  // The evaluation interpolates the ground truth between samples; below 100 Hz that
  // interpolation error would show in the results.
  s.groundtruth_rate_hz = o.number("groundtruth_rate_hz", 200.0, between(100.0, 10'000.0, "Hz"));
  s.object_label_rate_hz =
      o.number("object_label_rate_hz", 100.0, Range{0.0, 10'000.0, true, false, "Hz"});
  o.finish();
}

}  // namespace

std::unique_ptr<Scenario> load_scenario(const std::string& name_or_path,
                                        const ScenarioOverrides& overrides) {
  const std::string path = resolve_scenario_path(name_or_path);
  YAML::Node doc = load_merged_document(path);
  YamlMap top(doc, path, "");

  if (overrides.seed) top.set("seed", std::to_string(*overrides.seed));
  if (overrides.duration_s) top.set("duration_s", format_number(*overrides.duration_s));

  const std::string name = top.text("name", std::filesystem::path(path).stem().string());
  top.text("description", "");
  const std::uint64_t seed = top.integer("seed", 1, 0, UINT64_MAX);
  // Whole seconds: a double cannot hold nanoseconds since 1970 exactly.
  const std::uint64_t start_unix_s =
      top.integer("start_unix_s", kDefaultStartUnixS, 0, 9'000'000'000ull);
  const core::TimeNs start_ns = static_cast<core::TimeNs>(start_unix_s) * core::kNsPerSec;
  const std::optional<double> duration_s =
      top.optional_number("duration_s", Range{0.0, 1e6, true, false, "s"});

  const MaterialTable materials = read_materials(top.map("materials"));
  WorldParts world = read_world(top.map("world"), materials);
  Trajectory trajectory = read_trajectory(top.map("trajectory"), world.ground.surface, start_ns);
  // Divided, not multiplied by 1e-9, so that whole nanoseconds come back exactly from the text.
  const double duration =
      duration_s.value_or(static_cast<double>(trajectory.end_ns() - trajectory.start_ns()) / 1e9);
  top.set("duration_s", format_number(duration));

  const HeightField ground = world.ground.surface;
  auto scenario = std::make_unique<Scenario>(
      World(std::move(world.ground), std::move(world.solids)), std::move(trajectory));
  Scenario& s = *scenario;
  s.name = name;
  s.seed = seed;
  s.start_ns = start_ns;
  s.end_ns = start_ns + static_cast<core::TimeNs>(std::llround(duration * 1e9));
  s.objects = read_moving_objects(top.maps("moving_objects"), ground, materials, start_ns);
  s.smoke = read_smoke(top.map("smoke"), start_ns);
  read_sensors(top.map("sensors"), s);
  read_output(top.map("output"), s);
  top.finish();

  YAML::Emitter out;
  out << doc;
  s.resolved_yaml = std::string(out.c_str()) + "\n";
  return scenario;
}

}  // namespace lrodom::sim
