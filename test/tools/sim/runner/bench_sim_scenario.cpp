// Generation speed and memory of lrodom-sim on a whole scenario, the figures issue 4 asks for:
// seconds per simulated minute (median of --repeat runs) and the peak resident set after a short
// and after a full run, which stays flat when every output streams.
//
//   bench_sim_scenario [--scenario carpark] [--repeat 3] [--short 30]

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/sim/runner/scenario_runner.hpp"
#include "tools/sim/scenario/scenario_loader.hpp"

namespace {

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

struct Timed {
  double wall_s;
  double simulated_s;
  lrodom::sim::RunSummary summary;
};

Timed run(const std::string& name, std::optional<double> duration, const std::string& out) {
  lrodom::sim::ScenarioOverrides overrides;
  overrides.duration_s = duration;
  const auto start = std::chrono::steady_clock::now();
  const auto scenario = lrodom::sim::load_scenario(name, overrides);
  Timed t{0, lrodom::core::to_seconds(scenario->end_ns - scenario->start_ns),
          lrodom::sim::run_scenario(*scenario, out)};
  t.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::string name = "carpark";
  int repeat = 3;
  double short_s = 30.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string_view arg = argv[i];
    if (arg == "--scenario") {
      name = argv[i + 1];
    } else if (arg == "--repeat") {
      repeat = std::max(1, std::atoi(argv[i + 1]));
    } else if (arg == "--short") {
      short_s = std::atof(argv[i + 1]);
    } else {
      std::fprintf(stderr,
                   "usage: bench_sim_scenario [--scenario NAME] [--repeat N] [--short S]\n");
      return 2;
    }
  }
  const std::string out = std::filesystem::temp_directory_path().string() + "/bench_sim_scenario";
  try {
    const Timed brief = run(name, short_s, out);
    const double rss_short = peak_rss_mib();
    std::printf("%s, first %.0f s: %.2f s wall, peak RSS %.1f MiB\n", name.c_str(),
                brief.simulated_s, brief.wall_s, rss_short);
    std::vector<double> walls;
    Timed full{};
    for (int r = 0; r < repeat; ++r) {
      full = run(name, std::nullopt, out);
      walls.push_back(full.wall_s);
      std::printf("%s, whole run %d: %.1f s simulated in %.2f s wall\n", name.c_str(), r + 1,
                  full.simulated_s, full.wall_s);
    }
    std::sort(walls.begin(), walls.end());
    const double median = walls[walls.size() / 2];
    const double rays = static_cast<double>(full.summary.lidar.rays);
    std::printf(
        "median: %.2f s wall for %.1f s simulated = %.2f s per simulated minute; "
        "%.1f M LiDAR rays, %.2f M rays/s\n",
        median, full.simulated_s, median * 60.0 / full.simulated_s, rays / 1e6,
        rays / median / 1e6);
    const lrodom::sim::RunSummary& s = full.summary;
    const auto targets = static_cast<double>(s.can.radar_targets);
    std::printf(
        "labels: %llu scans, %llu degraded by smoke; radar %.1f %% ghosts, %.1f %% "
        "clutter; bus load %.1f %%, longest wait for the bus %.1f ms\n",
        static_cast<unsigned long long>(s.lidar.scans),
        static_cast<unsigned long long>(s.lidar.degraded_scans),
        100.0 * static_cast<double>(s.can.radar_ghosts) / targets,
        100.0 * static_cast<double>(s.can.radar_clutter) / targets, 100.0 * s.can.bus_load,
        static_cast<double>(s.can.max_wait_ns) * 1e-6);
    std::printf("peak RSS: %.1f MiB after %.0f s, %.1f MiB after the whole %.0f s (ratio %.2f)\n",
                rss_short, brief.simulated_s, peak_rss_mib(), full.simulated_s,
                peak_rss_mib() / rss_short);
    std::filesystem::remove_all(out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim_scenario: %s\n", e.what());
    return 1;
  }
  return 0;
}
