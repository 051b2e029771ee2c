#pragma once
// Finding a scenario file and resolving its `base:` chain into one YAML document.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace lrodom::sim {

// LRODOM_SCENARIO_DIR from the environment if set, else the compiled-in config/scenarios.
std::string scenario_dir();

// A built-in name ("carpark") is <scenario_dir()>/<name>.yaml; anything ending in .yaml or
// holding a '/' is a path. Throws ScenarioError when no such file exists, listing the built-ins.
std::string resolve_scenario_path(const std::string& name_or_path);

// The built-ins: the stems of the .yaml files in scenario_dir(), sorted.
std::vector<std::string> builtin_scenario_names();

// The file parsed, with its `base:` chain merged in and the `base` key removed. A base names a
// file as a path relative to the child's directory, or a bare name in the same directory. Maps
// merge deeply (the child's keys win); any other value, lists included, is replaced whole.
// Throws ScenarioError for a missing or unparsable file, a bad base or a cycle.
YAML::Node load_merged_document(const std::string& path);

}  // namespace lrodom::sim
