#include "tools/bench/sim_cache.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <system_error>

#include "tools/sim/runner/scenario_runner.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::bench {
namespace {

namespace fs = std::filesystem;

std::string cache_root() {
  if (const char* dir = std::getenv("LRODOM_SIM_CACHE"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
    return std::string(xdg) + "/lrodom-sim";
  }
  const char* home = std::getenv("HOME");
  return std::string(home != nullptr ? home : "/tmp") + "/.cache/lrodom-sim";
}

// FNV-1a, 64 bits: a stable name for the scenario's text (not a security hash).
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

SimulatedRun simulate_or_reuse(const std::string& scenario, std::optional<std::uint64_t> seed,
                               bool no_cache) {
  sim::ScenarioOverrides overrides;
  overrides.seed = seed;
  SimulatedRun run;
  run.scenario = sim::load_scenario(scenario, overrides);
  const std::string& text = run.scenario->resolved_yaml;
  char key[64];
  std::snprintf(key, sizeof key, "-seed%llu-%016llx-f%d",
                static_cast<unsigned long long>(run.scenario->seed),
                static_cast<unsigned long long>(fnv1a(text)), sim::kRunFormat);
  const fs::path final_dir = fs::path(cache_root()) / (run.scenario->name + key);
  run.dir = final_dir.string();
  if (!no_cache && fs::exists(final_dir / "scenario.yaml") &&
      read_file(final_dir / "scenario.yaml") == text) {
    run.reused = true;
    return run;
  }
  const fs::path temp = final_dir.string() + ".tmp-" + std::to_string(getpid());
  std::error_code ec;
  fs::remove_all(temp, ec);
  sim::run_scenario(*run.scenario, temp.string());
  fs::remove_all(final_dir, ec);
  fs::rename(temp, final_dir, ec);
  if (ec) throw std::runtime_error(final_dir.string() + ": " + ec.message());
  return run;
}

}  // namespace lrodom::bench
