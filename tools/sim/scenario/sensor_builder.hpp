#pragma once
// The scenario's `sensors:` section (LiDAR, radar, IMU, CAN bus) into the Scenario's setups.
// Sensor clocks take the run's start as their reference instant; seeds come from sensor_seeds.hpp.

#include "tools/sim/scenario/scenario.hpp"
#include "tools/sim/scenario/scenario_yaml.hpp"

namespace lrodom::sim {

void read_sensors(YamlMap sensors, Scenario& scenario);

}  // namespace lrodom::sim
