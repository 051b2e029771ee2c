#pragma once
// Simulated runs for the benches, kept between invocations: a run is simulated once per resolved
// scenario and reused while its directory holds that same scenario.yaml. The cache is keyed on
// the scenario's text and the simulator's run format (sim::kRunFormat, raised when the files it
// writes change); after any other change to the simulator, pass no_cache (or delete the
// directory) to simulate afresh.
//
// Cache directory: $LRODOM_SIM_CACHE, else $XDG_CACHE_HOME/lrodom-sim, else ~/.cache/lrodom-sim.
// A run is simulated into a temporary directory beside its final one and renamed into place
// when complete, so an interrupted run is never mistaken for a finished one.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::bench {

struct SimulatedRun {
  std::unique_ptr<sim::Scenario> scenario;
  std::string dir;      // holds lidar.pcap, can.log, labels/ ...
  bool reused = false;  // found in the cache
};

// Throws sim::ScenarioError for a bad scenario, std::runtime_error when the cache cannot be
// written.
SimulatedRun simulate_or_reuse(const std::string& scenario, std::optional<std::uint64_t> seed,
                               bool no_cache);

}  // namespace lrodom::bench
