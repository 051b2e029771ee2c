#pragma once
// Scenario files written into a fresh temporary directory, for the loader's tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tools/sim/scenario/scenario_loader.hpp"

namespace lrodom::sim::test {

class ScenarioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("lrodom_scenario_") + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  // The message of the ScenarioError that loading `path` throws, or "" if it loads.
  static std::string load_error(const std::string& path, const ScenarioOverrides& o = {}) {
    try {
      load_scenario(path, o);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

// The smallest valid scenario: a straight 50 m drive.
inline const std::string kMinimal = "trajectory:\n  waypoints: [[0, 0], [50, 0]]\n";

}  // namespace lrodom::sim::test
