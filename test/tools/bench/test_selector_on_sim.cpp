// The radar preprocessing and the input selector on a simulated run, decoded by the project's
// drivers and graded against the simulator's labels: the smoke that engulfs the vehicle for half
// a second is detected scan by scan, the ego-velocity matches the truth, and the walker ahead
// loses points to the dynamic removal. Graded with each scan judged on the radar cycle measured at
// its end (sensors.radar.scan_lead_ms: 0), and with lrodomd's default lead, which judges it on
// the cycle 50 ms before: the latency's price, shown.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test/tools/sim/runner/check_scenario.hpp"
#include "tools/bench/selector_bench.hpp"

namespace lrodom::bench {
namespace {

using namespace sim::test;  // NOLINT: the simulator tests' fixture

class SelectorOnSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = make_check_scenario(21).release();
    run_ = new RunDir(*scenario_);
    without_lead_ = new std::string(run_->path() + "-lead0");
    copy_without_lead(run_->path(), *without_lead_);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*without_lead_);
    delete without_lead_;
    delete run_;
    delete scenario_;
  }
  // The run with its lrodomd.yaml's radar given no lead.
  static void copy_without_lead(const std::string& from, const std::string& to) {
    std::filesystem::copy(from, to, std::filesystem::copy_options::recursive);
    const std::string yaml = slurp(from + "/lrodomd.yaml");
    const std::string radar_latency = "latency_ms: 5.000\n";
    const auto at = yaml.find(radar_latency);  // the radar's comes before the IMU's
    ASSERT_NE(at, std::string::npos);
    std::ofstream(to + "/lrodomd.yaml")
        << yaml.substr(0, at + radar_latency.size()) << "    scan_lead_ms: 0\n"
        << yaml.substr(at + radar_latency.size());
  }
  static sim::Scenario* scenario_;
  static RunDir* run_;
  static std::string* without_lead_;
};
sim::Scenario* SelectorOnSim::scenario_ = nullptr;
RunDir* SelectorOnSim::run_ = nullptr;
std::string* SelectorOnSim::without_lead_ = nullptr;

// The paper's switching: every scan decides for itself.
core::SelectorConfig without_hysteresis(core::SelectorMode mode) {
  core::SelectorConfig c;
  c.mode = mode;
  c.degeneracy.hysteresis_scans = 0;
  return c;
}

TEST_F(SelectorOnSim, ScanModeFindsTheSmokeAndTracksTheVelocity) {
  const SelectorFigures f =
      evaluate_selector(*scenario_, *without_lead_, without_hysteresis(core::SelectorMode::kScan));
  // 3 s at 10 scans/s; the deleted 0.3 s and the partial last scan are left out.
  EXPECT_GE(f.scans, 20u);
  // Noise is off in this scenario, but the CAN layout's 0.04 m/s steps, ghosts behind the wall
  // and the walker's targets that happen to fit the static motion still leave a few cm/s: the
  // issue's 0.05 m/s is the bound.
  EXPECT_EQ(f.ego_valid, f.radar_cycles);
  EXPECT_LT(f.ego_velocity_rmse, 0.05);
  // k = 5 / m leaves the LiDAR nothing but smoke within a metre: every degraded scan is found,
  // and no clear one is taken for degraded.
  EXPECT_GE(f.degeneracy.true_positive + f.degeneracy.false_negative, 4u);
  EXPECT_EQ(f.degeneracy.false_negative, 0u);
  EXPECT_EQ(f.degeneracy.false_positive, 0u);
  // The walker 10 m ahead is in the radar's view the whole time.
  EXPECT_GT(f.dynamic_points, 100u);
  EXPECT_GT(f.dynamic_removed, 0u);
  EXPECT_LT(f.static_wrongly_removed, 0.01);
}

TEST_F(SelectorOnSim, WithTheDefaultRadarLeadTheFirstSmokyScanMayBeUndecided) {
  // The first scan in the smoke, judged on the cycle 50 ms before its end, has its radar points in
  // fewer than the three sectors a decision needs: the clear decision holds for that scan. No
  // other changes, and nothing clear is taken for degraded.
  const SelectorFigures f =
      evaluate_selector(*scenario_, run_->path(), without_hysteresis(core::SelectorMode::kScan));
  EXPECT_GE(f.degeneracy.true_positive, 4u);
  EXPECT_EQ(f.degeneracy.false_negative, 1u);
  EXPECT_EQ(f.degeneracy.false_positive, 0u);
  EXPECT_LT(f.ego_velocity_rmse, 0.05);
  EXPECT_GT(f.dynamic_removed, 0u);
  EXPECT_LT(f.static_wrongly_removed, 0.01);
}

TEST_F(SelectorOnSim, TheDefaultHysteresisLagsByFiveScans) {
  // The default holds a decision until 5 scans disagree with it: the 5 scans of smoke are taken
  // for clear until the fifth, and the 5 after it for degraded. The price of the default, shown.
  const core::SelectorConfig defaults;
  ASSERT_EQ(defaults.degeneracy.hysteresis_scans, 5);
  const SelectorFigures f = evaluate_selector(*scenario_, *without_lead_, defaults);
  EXPECT_GE(f.degeneracy.true_positive, 1u);
  EXPECT_GE(f.degeneracy.false_negative, 1u);
  EXPECT_LE(f.degeneracy.false_negative, 4u);
  EXPECT_LE(f.degeneracy.false_positive, 5u);
}

TEST_F(SelectorOnSim, SectorModeDegradesEverySectorInTheSmoke) {
  const SelectorFigures f =
      evaluate_selector(*scenario_, *without_lead_, without_hysteresis(core::SelectorMode::kSector));
  EXPECT_EQ(f.degeneracy.false_negative, 0u);
  // The smoke fills every direction, so every sector of a degraded scan is degraded.
  EXPECT_GT(f.sectors.true_positive, 0u);
  EXPECT_EQ(f.sectors.false_negative, 0u);
}

}  // namespace
}  // namespace lrodom::bench
