#pragma once
// lrodomd.yaml for a simulated run: the daemon's `sensors:` section that matches the scenario
// (models, addresses, CAN ids, rates, latencies, extrinsics), so that replaying the run's
// captures needs no hand edits. docs/simulator.md describes the keys; the daemon's config loader
// is their reader.

#include <string>

#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::sim {

// Throws std::runtime_error when the file cannot be written.
void write_sensor_config(const Scenario& scenario, const std::string& path);

}  // namespace lrodom::sim
