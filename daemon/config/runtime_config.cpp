#include "daemon/config/runtime_config.hpp"

#include <sched.h>

#include <bit>
#include <cmath>
#include <string>

#include "daemon/config/yaml_map.hpp"

namespace lrodom::daemon {
namespace {

ThreadConfig read_thread(YamlMap m) {
  ThreadConfig c;
  c.priority = static_cast<int>(m.integer("priority", 0, 0, 99));
  const YAML::Node cpus = m.sequence("cpus");
  for (std::size_t i = 0; i < cpus.size(); ++i) {
    const std::string path = m.path_of("cpus") + "[" + std::to_string(i) + "]";
    const std::optional<std::uint64_t> cpu =
        cpus[i].IsScalar() ? parse_unsigned(cpus[i].Scalar()) : std::nullopt;
    if (!cpu || *cpu >= CPU_SETSIZE) {
      m.fail(path, yaml_text(cpus[i]) + " is not allowed (a CPU number, 0.." +
                       std::to_string(CPU_SETSIZE - 1) + ")");
    }
    c.cpus.push_back(static_cast<int>(*cpu));
  }
  m.finish();
  return c;
}

std::size_t ring_capacity(YamlMap& m, std::string_view key, std::size_t fallback,
                          std::size_t most) {
  const std::uint64_t n = m.integer(key, fallback, 1, most);
  if (!std::has_single_bit(n)) {
    m.fail(m.path_of(key), std::to_string(n) + " is not allowed (a power of two)");
  }
  return static_cast<std::size_t>(n);
}

}  // namespace

RuntimeConfig read_runtime(YamlMap& m) {
  RuntimeConfig c;
  c.scan_budget_ns = static_cast<core::TimeNs>(std::llround(
      1e6 * m.number("scan_budget_ms", static_cast<double>(c.scan_budget_ns) / 1e6,
                     Range{0.0, 10'000.0, true, false, "ms"})));
  c.stall_after_ns = static_cast<core::TimeNs>(std::llround(
      1e6 * m.number("stall_after_ms", static_cast<double>(c.stall_after_ns) / 1e6,
                     Range{200.0, 60'000.0, false, false, "ms"})));
  c.lock_memory = m.boolean("lock_memory", c.lock_memory);
  {
    YamlMap t = m.map("threads");
    c.lidar_thread = read_thread(t.map("lidar"));
    c.can_thread = read_thread(t.map("can"));
    c.core_thread = read_thread(t.map("core"));
    c.publisher_thread = read_thread(t.map("publisher"));
    t.finish();
  }
  {
    YamlMap r = m.map("rings");
    c.lidar_ring = ring_capacity(r, "lidar_scans", c.lidar_ring, 64);
    c.radar_ring = ring_capacity(r, "radar_cycles", c.radar_ring, 4096);
    c.imu_ring = ring_capacity(r, "imu_samples", c.imu_ring, 65536);
    c.pose_ring = ring_capacity(r, "poses", c.pose_ring, 4096);
    r.finish();
  }
  m.finish();
  return c;
}

LoggingConfig read_logging(YamlMap& m) {
  LoggingConfig c;
  c.level = m.enumeration("level", c.level, kLogLevelNames);
  m.finish();
  return c;
}

}  // namespace lrodom::daemon
