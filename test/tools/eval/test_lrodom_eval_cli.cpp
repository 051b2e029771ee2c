// lrodom-eval run as a program on files the test writes: exit status 0, 1 or 2, and what it
// prints.

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "test/tools/eval/trajectory_builders.hpp"
#include "tools/eval/tum_trajectory.hpp"

namespace lrodom::eval {
namespace {

struct ProgramRun {
  int exit_status = -1;
  std::string out;
  std::string err;
};

class LrodomEvalCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = std::filesystem::temp_directory_path().string() + "/lrodom-eval-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    dir_ = pattern;
    write("truth.tum", test::straight_line(30, 1.0, 100 * test::kMs));
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return dir_ + "/" + name; }

  void write(const std::string& name, const Trajectory& t) const {
    std::ofstream out(path(name));
    out << "# t x y z qx qy qz qw\n";
    write_tum(out, t);
  }

  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

  static std::string slurp(const std::string& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  ProgramRun run(const std::string& arguments) const {
    const std::string command = std::string("'") + LRODOM_EVAL_BINARY + "' " + arguments + " >'" +
                                path("out") + "' 2>'" + path("err") + "'";
    const int status = std::system(command.c_str());
    ProgramRun r;
    if (WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
    r.out = slurp(path("out"));
    r.err = slurp(path("err"));
    return r;
  }

  std::string files(const std::string& estimate) const {
    return "'" + path("truth.tum") + "' '" + path(estimate) + "'";
  }

  std::string dir_;
};

TEST_F(LrodomEvalCli, PrintsTextAndJson) {
  write("estimate.tum", test::straight_line(30, 1.02, 100 * test::kMs));
  const ProgramRun text = run(files("estimate.tum"));
  EXPECT_EQ(text.exit_status, 0) << text.err;
  EXPECT_NE(text.out.find("APE translation: RMSE"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("drift: 2.000 %"), std::string::npos) << text.out;

  const ProgramRun json = run("--json --align none --segment-m 5 " + files("estimate.tum"));
  EXPECT_EQ(json.exit_status, 0) << json.err;
  EXPECT_EQ(json.out.front(), '{');
  for (const char* key :
       {"\"ape_rmse\": ", "\"rpe_rmse_1frame\": ", "\"rpe_rmse_10m\": ", "\"drift_percent\": ",
        "\"matched_poses\": 30,", "\"alignment\": \"none\"", "\"segment_m\": 5,"}) {
    EXPECT_NE(json.out.find(key), std::string::npos) << key << " in " << json.out;
  }
}

TEST_F(LrodomEvalCli, OptionsReachTheEvaluation) {
  Trajectory late = test::straight_line(30, 1.0, 100 * test::kMs);
  for (StampedPose& p : late) p.time_ns += 20 * test::kMs;
  write("late.tum", late);
  EXPECT_EQ(run(files("late.tum")).exit_status, 1);
  const ProgramRun wider = run("--max-dt 0.025 --json " + files("late.tum"));
  EXPECT_EQ(wider.exit_status, 0) << wider.err;
  EXPECT_NE(wider.out.find("\"matched_poses\": 30,"), std::string::npos) << wider.out;
  const ProgramRun interpolated = run("--interpolate --align sim3 --json " + files("late.tum"));
  EXPECT_EQ(interpolated.exit_status, 0) << interpolated.err;
  EXPECT_NE(interpolated.out.find("\"matched_poses\": 29,"), std::string::npos);
  EXPECT_NE(interpolated.out.find("\"interpolate\": true"), std::string::npos);
  EXPECT_NE(interpolated.out.find("\"alignment\": \"sim3\""), std::string::npos);
}

TEST_F(LrodomEvalCli, ABadLineIsExitOneNamingFileAndLine) {
  write("bad.tum", "# header\n1.0 0 0 0 0 0 0 1\n2.0 0 0 nan 0 0 0 1\n");
  const ProgramRun r = run(files("bad.tum"));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find(path("bad.tum") + ":3: z 'nan' is not a finite number"), std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST_F(LrodomEvalCli, AMissingFileOrTooFewMatchesIsExitOne) {
  EXPECT_EQ(run(files("missing.tum")).exit_status, 1);
  write("two.tum", test::straight_line(2, 1.0, 100 * test::kMs));
  const ProgramRun r = run(files("two.tum"));
  EXPECT_EQ(r.exit_status, 1);
  EXPECT_NE(r.err.find("alignment needs at least 3 matched poses"), std::string::npos) << r.err;
}

TEST_F(LrodomEvalCli, BadUsageIsExitTwo) {
  write("estimate.tum", test::straight_line(30, 1.0, 100 * test::kMs));
  EXPECT_EQ(run("'" + path("truth.tum") + "'").exit_status, 2);
  EXPECT_EQ(run(files("estimate.tum") + " '" + path("truth.tum") + "'").exit_status, 2);
  EXPECT_EQ(run("--frobnicate " + files("estimate.tum")).exit_status, 2);
  EXPECT_EQ(run("--align affine " + files("estimate.tum")).exit_status, 2);
  EXPECT_EQ(run("--max-dt -1 " + files("estimate.tum")).exit_status, 2);
  EXPECT_EQ(run("--segment-m 0 " + files("estimate.tum")).exit_status, 2);
  EXPECT_EQ(run(files("estimate.tum") + " --max-dt").exit_status, 2);
  const ProgramRun r = run("--segment-m ten " + files("estimate.tum"));
  EXPECT_NE(r.err.find("--segment-m needs a positive length, got 'ten'"), std::string::npos);
  EXPECT_NE(r.err.find("usage: lrodom-eval"), std::string::npos);
}

TEST_F(LrodomEvalCli, HelpIsExitZero) {
  const ProgramRun r = run("--help");
  EXPECT_EQ(r.exit_status, 0);
  EXPECT_NE(r.out.find("usage: lrodom-eval [options] GROUNDTRUTH.tum ESTIMATE.tum"),
            std::string::npos);
  EXPECT_NE(r.out.find("drift"), std::string::npos);
}

}  // namespace
}  // namespace lrodom::eval
