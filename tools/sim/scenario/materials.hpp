#pragma once
// The named materials a scenario's primitives refer to: a built-in set with values chosen to
// look plausible to the sensors, which a scenario's `materials:` map may override or extend.

#include <map>
#include <string>

#include "tools/sim/scenario/scenario_yaml.hpp"
#include "tools/sim/world/material.hpp"

namespace lrodom::sim {

using MaterialTable = std::map<std::string, Material, std::less<>>;

// The built-ins, documented in config/scenarios/README.md.
const MaterialTable& builtin_materials();

// Reads `materials:` (writing every built-in into it, so the resolved scenario lists them all)
// and returns the table.
MaterialTable read_materials(YamlMap materials);

// The material `key` names in `owner` (default `fallback`); an unknown name is an error listing
// the known ones.
Material read_material(YamlMap& owner, const MaterialTable& table, const char* key,
                       const char* fallback);

}  // namespace lrodom::sim
