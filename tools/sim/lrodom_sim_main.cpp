// lrodom-sim: writes what the vehicle would record on a simulated run, with its ground truth.
//
//   lrodom-sim --scenario NAME|FILE.yaml [--seed N] [--duration S] --out DIR [--quiet]
//   lrodom-sim --list
//
// Exit status: 0 done, 1 the run failed (a bad scenario, an unwritable file), 2 bad usage.

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <string_view>

#include "tools/sim/runner/scenario_runner.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace {

using lrodom::sim::ScenarioOverrides;

constexpr const char* kUsage =
    "usage: lrodom-sim --scenario NAME|FILE.yaml [--seed N] [--duration S] --out DIR [--quiet]\n"
    "       lrodom-sim --list\n"
    "Writes DIR/lidar.pcap, can.log, groundtruth.tum, labels/, lrodomd.yaml and scenario.yaml.\n"
    "--seed N       the scenario's random seed (default: the scenario's own)\n"
    "--duration S   seconds to simulate (default: the whole trajectory)\n"
    "--list         the built-in scenarios\n";

int usage_error(const std::string& why) {
  std::fprintf(stderr, "lrodom-sim: %s\n%s", why.c_str(), kUsage);
  return 2;
}

// Whole-string number parses, so that "12x" is an error rather than 12.
std::optional<std::uint64_t> parse_seed(const std::string& text) {
  if (text.empty() || text[0] == '-') return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
  if (errno != 0 || *end != '\0') return std::nullopt;
  return v;
}

std::optional<double> parse_duration(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v > 0.0) || v > 1e6) return std::nullopt;
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_name;
  std::string out_dir;
  ScenarioOverrides overrides;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const auto value = [&](std::string& into) {
      if (i + 1 >= argc) return false;
      into = argv[++i];
      return true;
    };
    std::string text;
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "--list") {
      for (const std::string& name : lrodom::sim::builtin_scenario_names()) {
        std::printf("%s\n", name.c_str());
      }
      return 0;
    } else if (arg == "--scenario") {
      if (!value(scenario_name)) return usage_error("--scenario needs a name or a file");
    } else if (arg == "--out") {
      if (!value(out_dir)) return usage_error("--out needs a directory");
    } else if (arg == "--seed") {
      if (!value(text) || !(overrides.seed = parse_seed(text))) {
        return usage_error("--seed needs a non-negative integer, got '" + text + "'");
      }
    } else if (arg == "--duration") {
      if (!value(text) || !(overrides.duration_s = parse_duration(text))) {
        return usage_error("--duration needs seconds in (0, 1e6], got '" + text + "'");
      }
    } else if (arg == "--quiet") {
      quiet = true;
    } else {
      return usage_error("unknown argument '" + std::string(arg) + "'");
    }
  }
  if (scenario_name.empty()) return usage_error("--scenario is required");
  if (out_dir.empty()) return usage_error("--out is required");

  try {
    const auto wall_start = std::chrono::steady_clock::now();
    const auto scenario = lrodom::sim::load_scenario(scenario_name, overrides);
    const lrodom::sim::RunSummary s = lrodom::sim::run_scenario(*scenario, out_dir);
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const double simulated_s = lrodom::core::to_seconds(scenario->end_ns - scenario->start_ns);
    if (!quiet) {
      std::printf("scenario %s, seed %llu, %.1f s simulated into %s\n", scenario->name.c_str(),
                  static_cast<unsigned long long>(scenario->seed), simulated_s, out_dir.c_str());
      std::printf(
          "lidar: %llu data packets (%llu deleted), %llu position packets, %llu scans, "
          "%llu degraded by smoke\n",
          static_cast<unsigned long long>(s.lidar.data_packets),
          static_cast<unsigned long long>(s.lidar.deleted_packets),
          static_cast<unsigned long long>(s.lidar.position_packets),
          static_cast<unsigned long long>(s.lidar.scans),
          static_cast<unsigned long long>(s.lidar.degraded_scans));
      std::printf(
          "can: %llu frames, %llu radar cycles (%llu targets), %llu imu samples, "
          "bus load %.1f %%, longest wait for the bus %.2f ms\n",
          static_cast<unsigned long long>(s.can.frames),
          static_cast<unsigned long long>(s.can.radar_cycles),
          static_cast<unsigned long long>(s.can.radar_targets),
          static_cast<unsigned long long>(s.can.imu_samples), 100.0 * s.can.bus_load,
          static_cast<double>(s.can.max_wait_ns) * 1e-6);
      std::printf("truth: %llu poses, %llu object lines\n",
                  static_cast<unsigned long long>(s.truth.poses),
                  static_cast<unsigned long long>(s.truth.object_lines));
      std::printf("took %.1f s: %.1f s per simulated minute\n", wall_s,
                  simulated_s > 0 ? wall_s * 60.0 / simulated_s : 0.0);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lrodom-sim: %s\n", e.what());
    return 1;
  }
}
