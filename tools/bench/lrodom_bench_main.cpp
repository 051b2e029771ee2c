// lrodom-bench: lrodom's algorithms over simulated runs, graded against the simulator's truth.
//
//   lrodom-bench selector --scenario NAME [--seed N] [--mode scan|sector] [--json] [--no-cache]
//   lrodom-bench lio --scenario NAME [--seed N] [--method lidar|radar|fusion] [--tum-out F]
//                    [--no-radar-velocity] [--json] [--no-cache]
//   lrodom-bench lio --config C --pcap P --candump L [--groundtruth F] [--method M]
//                    [--tum-out F] [--json]
//
// Exit status: 0 done, 1 the run failed, 2 bad usage.
//
// This binary replaces the global operator new to count allocations (the lio bench reports them
// per scan); it forwards to malloc.

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "tools/bench/lio_bench.hpp"
#include "tools/bench/selector_bench.hpp"

namespace {

constexpr const char* kUsage =
    "usage: lrodom-bench selector --scenario NAME|FILE.yaml [--seed N] [--mode scan|sector] "
    "[--json] [--no-cache]\n"
    "       lrodom-bench lio --scenario NAME|FILE.yaml [--seed N] [--method lidar|radar|fusion]\n"
    "                        [--tum-out FILE] [--scans-csv FILE] [--no-radar-velocity] [--json]\n"
    "                        [--no-cache]\n"
    "       lrodom-bench lio --config LRODOMD.yaml --pcap FILE --candump FILE\n"
    "                        [--groundtruth FILE.tum] [--method M] [--tum-out FILE]\n"
    "                        [--scans-csv FILE] [--json]\n"
    "Simulates the scenario (or reuses the cached run) and decodes its captures. selector grades\n"
    "the radar ego-velocity, the LiDAR degeneracy decisions and the dynamic-point removal\n"
    "against the simulator's labels; lio runs the whole odometry pipeline (drivers, selector,\n"
    "filter) in one thread and grades the trajectory against the ground truth (the simulator's,\n"
    "or --groundtruth's, on the host clock the captures were recorded on). LRODOMD.yaml: the\n"
    "daemon's configuration (the one lrodom-sim writes beside its captures will do); its\n"
    "odometry: section applies, and --method and --no-radar-velocity override it.\n"
    "--no-radar-velocity: the radar's static points only, no Doppler velocity update (the\n"
    "paper's use of the radar). --scans-csv: one row per scan of the odometry's report\n"
    "(statuses, velocity updates, the points' smallest position information, the degenerate\n"
    "directions, the body velocity).\n";

int usage_error(const std::string& why) {
  std::fprintf(stderr, "lrodom-bench: %s\n%s", why.c_str(), kUsage);
  return 2;
}

std::atomic<std::uint64_t> g_allocations{0};

// The options both benches share, and the command's own ones left for it.
struct CommonOptions {
  std::string scenario;  // empty: not given
  std::optional<std::uint64_t> seed;
  bool json = false;
  bool no_cache = false;
};

// Parses argv[2..]; `own(arg, value, why)` takes a command's own option (value: the argument
// after it, nullptr when there is none) and returns how many arguments it used: 0 when it does
// not know the option (why: an error message, if it knows what is wrong), 1 for a flag, 2 for
// an option with its value. Returns an error message or "".
template <typename Own>
std::string parse(int argc, char** argv, CommonOptions& common, Own own) {
  for (int i = 2; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    if (arg == "--scenario" && value != nullptr) {
      common.scenario = argv[++i];
    } else if (arg == "--seed" && value != nullptr) {
      const std::string text = argv[++i];
      char* end = nullptr;
      errno = 0;
      const unsigned long long seed = std::strtoull(text.c_str(), &end, 0);
      if (text.empty() || text[0] == '-' || errno != 0 || *end != '\0') {
        return "--seed needs a non-negative integer, got '" + text + "'";
      }
      common.seed = seed;
    } else if (arg == "--json") {
      common.json = true;
    } else if (arg == "--no-cache") {
      common.no_cache = true;
    } else {
      std::string error;
      const int used = own(arg, value, error);
      if (used == 0) {
        return error.empty() ? "unknown or incomplete argument '" + std::string(arg) + "'" : error;
      }
      i += used - 1;
    }
  }
  return "";
}

int run_selector(int argc, char** argv) {
  lrodom::bench::SelectorBenchOptions options;
  CommonOptions common;
  const std::string error =
      parse(argc, argv, common, [&](std::string_view arg, const char* value, std::string& why) {
        if (arg != "--mode" || value == nullptr) return 0;
        const auto mode = lrodom::core::enum_from_name<lrodom::core::SelectorMode>(
            lrodom::core::kSelectorModeNames, value);
        if (!mode) {
          why = "--mode is scan or sector, got '" + std::string(value) + "'";
          return 0;
        }
        options.mode = *mode;
        return 2;
      });
  if (!error.empty()) return usage_error(error);
  if (common.scenario.empty()) return usage_error("--scenario is required");
  options.scenario = common.scenario;
  options.seed = common.seed;
  options.no_cache = common.no_cache;
  const lrodom::bench::SelectorFigures figures = lrodom::bench::run_selector_bench(options);
  if (common.json) {
    lrodom::bench::print_json(figures, options.mode);
  } else {
    lrodom::bench::print_text(figures, options.mode);
  }
  return 0;
}

int run_lio(int argc, char** argv) {
  lrodom::bench::LioBenchOptions options;
  lrodom::bench::LioCaptureOptions captures;
  CommonOptions common;
  const std::string error =
      parse(argc, argv, common, [&](std::string_view arg, const char* value, std::string& why) {
        if (arg == "--no-radar-velocity") {
          options.radar_velocity = false;
          return 1;
        }
        if (value == nullptr) return 0;
        for (const auto& [name, field] :
             {std::pair{"--tum-out", &options.tum_out},
              std::pair{"--scans-csv", &options.scans_csv}, std::pair{"--config", &captures.config},
              std::pair{"--pcap", &captures.pcap}, std::pair{"--candump", &captures.candump},
              std::pair{"--groundtruth", &captures.groundtruth}}) {
          if (arg == name) {
            *field = value;
            return 2;
          }
        }
        if (arg != "--method") return 0;
        const auto method = lrodom::core::enum_from_name<lrodom::core::OdometryMethod>(
            lrodom::core::kOdometryMethodNames, value);
        if (!method) {
          why = "--method is lidar, radar or fusion, got '" + std::string(value) + "'";
          return 0;
        }
        options.method = *method;
        captures.method = *method;
        return 2;
      });
  if (!error.empty()) return usage_error(error);
  const bool recorded = !captures.config.empty() || !captures.pcap.empty() ||
                        !captures.candump.empty() || !captures.groundtruth.empty();
  if (recorded == !common.scenario.empty()) {
    return usage_error("give either --scenario, or --config, --pcap and --candump");
  }
  if (recorded && (captures.config.empty() || captures.pcap.empty() || captures.candump.empty())) {
    return usage_error("a recorded run needs --config, --pcap and --candump");
  }
  if (recorded && (common.seed || common.no_cache)) {
    return usage_error("--seed and --no-cache are for --scenario");
  }
  const auto allocations = [] { return g_allocations.load(std::memory_order_relaxed); };
  lrodom::bench::LioFigures figures;
  if (recorded) {
    captures.tum_out = options.tum_out;
    captures.scans_csv = options.scans_csv;
    captures.radar_velocity = options.radar_velocity;
    figures = lrodom::bench::run_lio_on_captures(captures, allocations);
  } else {
    options.scenario = common.scenario;
    options.seed = common.seed;
    options.no_cache = common.no_cache;
    figures = lrodom::bench::run_lio_bench(options, allocations);
  }
  if (common.json) {
    lrodom::bench::print_json(figures);
  } else {
    lrodom::bench::print_text(figures);
  }
  return 0;
}

}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
[[gnu::noinline]] void* operator new(std::size_t size, std::align_val_t al) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t al) { return operator new(size, al); }
// The nothrow forms too (std::stable_sort's buffer uses them), so that every new of this binary
// pairs with the deletes below.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
void* operator new(std::size_t size, std::align_val_t al, const std::nothrow_t&) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(al);
  return std::aligned_alloc(a, (size + a - 1) / a * a);
}
void* operator new[](std::size_t size, std::align_val_t al, const std::nothrow_t& tag) noexcept {
  return operator new(size, al, tag);
}
// Not inlined, new nor delete: g++ would otherwise see free() meet a new-expression's
// pointer and warn (-Wmismatched-new-delete), although these operators new are malloc.
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete[](void* p, std::align_val_t,
                                         const std::nothrow_t&) noexcept {
  std::free(p);
}

int main(int argc, char** argv) {
  if (argc < 2) return usage_error("which bench? (selector or lio)");
  const std::string_view command = argv[1];
  if (command == "--help" || command == "-h") {
    std::fputs(kUsage, stdout);
    return 0;
  }
  try {
    if (command == "selector") return run_selector(argc, argv);
    if (command == "lio") return run_lio(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lrodom-bench: %s\n", e.what());
    return 1;
  }
  return usage_error("unknown bench '" + std::string(command) + "'");
}
