#pragma once
// Loading a scenario: a YAML file (config/scenarios/README.md documents every key) into a fully
// built Scenario, and the list of built-in scenarios.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tools/sim/scenario/scenario.hpp"
#include "tools/sim/scenario/scenario_error.hpp"

namespace lrodom::sim {

// Command-line values that replace the file's.
struct ScenarioOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
};

// name_or_path: a built-in name ("carpark"), looked up as <dir>/<name>.yaml, or a path to a
// .yaml file. dir: the LRODOM_SCENARIO_DIR environment variable if set, else the source tree's
// config/scenarios. Throws ScenarioError naming the file, the key path, the bad value and what
// is allowed ("config/scenarios/carpark.yaml: world.boxes[3].size: [-1, 2, 3] is not a size
// (3 numbers, each 0 < value <= 10000 m)").
std::unique_ptr<Scenario> load_scenario(const std::string& name_or_path,
                                        const ScenarioOverrides& overrides = {});

// The built-in scenarios' names, sorted.
std::vector<std::string> builtin_scenario_names();

}  // namespace lrodom::sim
