#pragma once
// The scenario's `world:` section: the ground and the static solids, with convenience lists
// (rows of boxes or cylinders, trees) expanded into primitives. A primitive placed by `xy` stands
// on the ground: its bottom is at the ground height under its centre.

#include <vector>

#include "tools/sim/scenario/materials.hpp"
#include "tools/sim/scenario/scenario_yaml.hpp"
#include "tools/sim/world/world.hpp"

namespace lrodom::sim {

struct WorldParts {
  Ground ground;
  std::vector<Solid> solids;
};

WorldParts read_world(YamlMap world, const MaterialTable& materials);

}  // namespace lrodom::sim
