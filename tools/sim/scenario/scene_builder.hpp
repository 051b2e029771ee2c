#pragma once
// The scenario's moving parts: the vehicle's trajectory, the moving objects and the smoke. Each
// reader builds the simulator's object and turns its std::invalid_argument into a ScenarioError
// at the section's key path.

#include "core/common/time.hpp"
#include "tools/sim/motion/trajectory.hpp"
#include "tools/sim/scenario/materials.hpp"
#include "tools/sim/scenario/scenario_yaml.hpp"
#include "tools/sim/scene/moving_objects.hpp"
#include "tools/sim/scene/smoke_field.hpp"
#include "tools/sim/world/height_field.hpp"

namespace lrodom::sim {

Trajectory read_trajectory(YamlMap trajectory, const HeightField& ground, core::TimeNs start_ns);

// `list` is the `moving_objects` list (its YamlMaps).
MovingObjects read_moving_objects(std::vector<YamlMap> list, const HeightField& ground,
                                  const MaterialTable& materials, core::TimeNs start_ns);

SmokeField read_smoke(YamlMap smoke, core::TimeNs start_ns);

}  // namespace lrodom::sim
