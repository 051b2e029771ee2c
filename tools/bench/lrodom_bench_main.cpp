// lrodom-bench: lrodom's algorithms over simulated runs, graded against the simulator's truth.
//
//   lrodom-bench selector --scenario NAME [--seed N] [--mode scan|sector] [--json] [--no-cache]
//
// Exit status: 0 done, 1 the run failed, 2 bad usage.

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "tools/bench/selector_bench.hpp"

namespace {

constexpr const char* kUsage =
    "usage: lrodom-bench selector --scenario NAME|FILE.yaml [--seed N] [--mode scan|sector] "
    "[--json] [--no-cache]\n"
    "Simulates the scenario (or reuses the cached run), decodes its captures and grades the\n"
    "radar ego-velocity, the LiDAR degeneracy decisions and the dynamic-point removal against\n"
    "the simulator's labels.\n";

int usage_error(const std::string& why) {
  std::fprintf(stderr, "lrodom-bench: %s\n%s", why.c_str(), kUsage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage_error("which bench? (selector)");
  const std::string_view command = argv[1];
  if (command == "--help" || command == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (command != "selector") return usage_error("unknown bench '" + std::string(command) + "'");
  lrodom::bench::SelectorBenchOptions options;
  bool json = false;
  bool have_scenario = false;
  for (int i = 2; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--scenario" && has_value) {
      options.scenario = argv[++i];
      have_scenario = true;
    } else if (arg == "--seed" && has_value) {
      const std::string text = argv[++i];
      char* end = nullptr;
      errno = 0;
      const unsigned long long seed = std::strtoull(text.c_str(), &end, 0);
      if (text.empty() || text[0] == '-' || errno != 0 || *end != '\0') {
        return usage_error("--seed needs a non-negative integer, got '" + text + "'");
      }
      options.seed = seed;
    } else if (arg == "--mode" && has_value) {
      const std::string_view mode = argv[++i];
      if (mode == "scan") {
        options.mode = lrodom::core::SelectorMode::kScan;
      } else if (mode == "sector") {
        options.mode = lrodom::core::SelectorMode::kSector;
      } else {
        return usage_error("--mode is scan or sector, got '" + std::string(mode) + "'");
      }
    } else if (arg == "--json") {
      json = true;
    } else if (arg == "--no-cache") {
      options.no_cache = true;
    } else {
      return usage_error("unknown or incomplete argument '" + std::string(arg) + "'");
    }
  }
  if (!have_scenario) return usage_error("--scenario is required");
  try {
    const lrodom::bench::SelectorFigures figures = lrodom::bench::run_selector_bench(options);
    if (json) {
      lrodom::bench::print_json(figures, options.mode);
    } else {
      lrodom::bench::print_text(figures, options.mode);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lrodom-bench: %s\n", e.what());
    return 1;
  }
}
