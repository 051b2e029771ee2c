// lrodomd.yaml's runtime: and logging: sections: the defaults, written values reaching their
// fields, and bad values refused with their path and what is allowed.

#include <gtest/gtest.h>

#include "test/daemon/config/config_text.hpp"
#include "test/support/has_text.hpp"

namespace lrodom::daemon {
namespace {

using test::error_of;
using test::kSimulatorSensors;

using lrodom::test::has;

TEST(RuntimeConfig, AbsentSectionsGiveTheDefaults) {
  const LrodomdConfig c = parse_config(kSimulatorSensors, "test.yaml");
  EXPECT_EQ(c.runtime.scan_budget_ns, 50'000'000);
  EXPECT_FALSE(c.runtime.lock_memory);
  EXPECT_EQ(c.runtime.core_thread.priority, 0);
  EXPECT_TRUE(c.runtime.core_thread.cpus.empty());
  EXPECT_EQ(c.runtime.lidar_ring, 4u);
  EXPECT_EQ(c.runtime.imu_ring, 1024u);
  EXPECT_EQ(c.logging.level, LogLevel::kInfo);
}

TEST(RuntimeConfig, WrittenValuesReachTheirFields) {
  const LrodomdConfig c = parse_config(kSimulatorSensors + R"(runtime:
  scan_budget_ms: 20.5
  lock_memory: true
  threads:
    core: {priority: 80, cpus: [1]}
    lidar: {priority: 70, cpus: [0, 1]}
  rings: {lidar_scans: 8, imu_samples: 2048}
logging: {level: debug}
)",
                                       "test.yaml");
  EXPECT_EQ(c.runtime.scan_budget_ns, 20'500'000);
  EXPECT_TRUE(c.runtime.lock_memory);
  EXPECT_EQ(c.runtime.core_thread.priority, 80);
  EXPECT_EQ(c.runtime.core_thread.cpus, std::vector<int>{1});
  EXPECT_EQ(c.runtime.lidar_thread.cpus, (std::vector<int>{0, 1}));
  EXPECT_EQ(c.runtime.can_thread.priority, 0);
  EXPECT_EQ(c.runtime.lidar_ring, 8u);
  EXPECT_EQ(c.runtime.imu_ring, 2048u);
  EXPECT_EQ(c.logging.level, LogLevel::kDebug);
}

TEST(RuntimeConfig, BadValuesNameTheirPath) {
  const auto error = [](const std::string& section) {
    return error_of(kSimulatorSensors + section);
  };
  EXPECT_TRUE(has(error("runtime: {threads: {core: {priority: 100}}}\n"),
                  "runtime.threads.core.priority: 100 is not allowed (an integer 0..99"))
      << error("runtime: {threads: {core: {priority: 100}}}\n");
  EXPECT_TRUE(has(error("runtime: {threads: {can: {cpus: [0, x]}}}\n"),
                  "runtime.threads.can.cpus[1]: x is not allowed (a CPU number"));
  EXPECT_TRUE(has(error("runtime: {rings: {imu_samples: 1000}}\n"),
                  "runtime.rings.imu_samples: 1000 is not allowed (a power of two)"));
  EXPECT_TRUE(has(error("runtime: {scan_budget_ms: 0}\n"), "runtime.scan_budget_ms: 0"));
  EXPECT_TRUE(has(error("runtime: {threads: {gpu: {}}}\n"), "runtime.threads.gpu"));
  EXPECT_TRUE(has(error("logging: {level: loud}\n"), "logging.level: loud"))
      << error("logging: {level: loud}\n");
}

}  // namespace
}  // namespace lrodom::daemon
