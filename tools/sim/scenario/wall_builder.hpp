#pragma once
// The scenario's `world.walls[]`: straight or curved walls (and, lifted off the ground, ceilings)
// along a polyline with rounded corners, built from yawed boxes, with fixtures (lights, fans,
// cabinets) repeated along them. A road tunnel is two walls and a ceiling on one centre line.

#include <vector>

#include "tools/sim/scenario/materials.hpp"
#include "tools/sim/scenario/scenario_yaml.hpp"
#include "tools/sim/world/height_field.hpp"
#include "tools/sim/world/world.hpp"

namespace lrodom::sim {

void read_walls(YamlMap& world, const HeightField& ground, const MaterialTable& materials,
                std::vector<Solid>& solids);

}  // namespace lrodom::sim
