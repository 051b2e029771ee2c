// The TUM reader against hand-written files: the simulator's lines, times to the nanosecond, and
// each kind of bad line named by its line number.

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "tools/eval/tum_trajectory.hpp"

namespace lrodom::eval {
namespace {

Trajectory read(const std::string& text) {
  std::istringstream in(text);
  return read_tum(in, "run.tum");
}

// The message of the error reading `text` throws; empty if it reads.
std::string error_reading(const std::string& text) {
  try {
    read(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kGoodLine = "1.0 0 0 0 0 0 0 1\n";

TEST(TumTrajectory, ReadsTheSimulatorsLinesToTheNanosecond) {
  // As tools/sim/motion/tum_writer.cpp prints them; through a double the time would be off by
  // up to 120 ns.
  const Trajectory t = read(
      "# lrodom-sim ground truth, body (IMU) frame in the world frame: t x y z qx qy qz qw\n"
      "1780308000.123456789 1.250000 -2.000000 0.400000 0.000000000 0.000000000 0.707106781 "
      "0.707106781\n"
      "1780308000.133456789 1.260000 -2.000000 0.400000 0.000000000 0.000000000 0.000000000 "
      "1.000000000\n");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].time_ns, 1'780'308'000'123'456'789);
  EXPECT_EQ(t[1].time_ns, 1'780'308'000'133'456'789);
  EXPECT_EQ(t[0].position, Eigen::Vector3d(1.25, -2.0, 0.4));
  EXPECT_NEAR(t[0].orientation.z(), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(t[0].orientation.w(), std::sqrt(0.5), 1e-9);
  EXPECT_DOUBLE_EQ(t[0].orientation.norm(), 1.0);
}

TEST(TumTrajectory, ReadsShortNegativeAndOverPreciseTimes) {
  const Trajectory t = read(
      "-0.25 0 0 0 0 0 0 1\n"
      "7 0 0 0 0 0 0 1\n"
      "12.345678901 0 0 0 0 0 0 1\n"
      "12.5 0 0 0 0 0 0 1\n"
      "13.1234567895 0 0 0 0 0 0 1\n"
      "14.12345678949 0 0 0 0 0 0 1\n");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].time_ns, -250'000'000);
  EXPECT_EQ(t[1].time_ns, 7'000'000'000);
  EXPECT_EQ(t[2].time_ns, 12'345'678'901);
  EXPECT_EQ(t[3].time_ns, 12'500'000'000);
  EXPECT_EQ(t[4].time_ns, 13'123'456'790);  // the tenth decimal rounds up
  EXPECT_EQ(t[5].time_ns, 14'123'456'789);  // and down
}

TEST(TumTrajectory, SkipsCommentsAndBlankLinesAndAcceptsTabsAndCrlf) {
  const Trajectory t = read(
      "# header\n"
      "\n"
      "   \t\n"
      "  # indented comment\n"
      "1.0\t2 3 4  0 0 0 1\r\n"
      "2.0 5 6 7 0 0 0 1\r\n");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].position, Eigen::Vector3d(2, 3, 4));
  EXPECT_EQ(t[1].position, Eigen::Vector3d(5, 6, 7));
}

TEST(TumTrajectory, NormalisesAQuaternionSlightlyOffUnit) {
  const Trajectory t = read("1.0 0 0 0 0 0 0 1.0004\n");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_DOUBLE_EQ(t[0].orientation.w(), 1.0);
}

TEST(TumTrajectory, AnEmptyFileHasNoPoses) { EXPECT_TRUE(read("# nothing yet\n").empty()); }

TEST(TumTrajectory, WrongFieldCountNamesTheLine) {
  const std::string e = error_reading(std::string("# header\n") + kGoodLine + "2.0 0 0 0 0 0 1\n");
  EXPECT_NE(e.find("run.tum:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("7 fields, expected 8"), std::string::npos) << e;
  EXPECT_NE(error_reading("1.0 0 0 0 0 0 0 1 9\n").find("run.tum:1: 9 fields"), std::string::npos);
}

TEST(TumTrajectory, NonFiniteAndNonNumbersNameTheField) {
  EXPECT_NE(error_reading(std::string(kGoodLine) + "2.0 nan 0 0 0 0 0 1\n")
                .find("run.tum:2: x 'nan' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_reading("1.0 0 0 0 0 0 0 inf\n").find("run.tum:1: qw 'inf' is not a finite"),
            std::string::npos);
  EXPECT_NE(error_reading("1.0 0 1,5 0 0 0 0 1\n").find("run.tum:1: y '1,5' is not a finite"),
            std::string::npos);
  EXPECT_NE(error_reading("1.0 0 0 1e999 0 0 0 1\n").find("run.tum:1: z '1e999'"),
            std::string::npos);
}

TEST(TumTrajectory, TimeMustBeDecimalSeconds) {
  for (const char* time : {"1.2.3", "1e9", "nan", "abc", "-", "1.", ".5", "+1.0"}) {
    const std::string e = error_reading(std::string(time) + " 0 0 0 0 0 0 1\n");
    EXPECT_NE(e.find("run.tum:1: time '" + std::string(time) + "' is not decimal seconds"),
              std::string::npos)
        << time << ": " << e;
  }
  EXPECT_NE(error_reading("99999999999 0 0 0 0 0 0 1\n").find("is not decimal seconds"),
            std::string::npos);
}

TEST(TumTrajectory, QuaternionFarFromUnitIsAnError) {
  const std::string e = error_reading("1.0 0 0 0 0 0 0 0.9\n");
  EXPECT_NE(e.find("run.tum:1: quaternion norm 0.9"), std::string::npos) << e;
  EXPECT_NE(error_reading("1.0 0 0 0 0 0 0 0\n").find("quaternion norm 0.0"), std::string::npos);
}

TEST(TumTrajectory, TimeMustIncrease) {
  const std::string same = error_reading(std::string(kGoodLine) + kGoodLine);
  EXPECT_NE(same.find("run.tum:2: time 1.000000000 is not after the previous pose's 1.000000000"),
            std::string::npos)
      << same;
  const std::string back = error_reading(std::string(kGoodLine) + "\n0.999999999 0 0 0 0 0 0 1\n");
  EXPECT_NE(back.find("run.tum:3: time 0.999999999 is not after"), std::string::npos) << back;
}

TEST(TumTrajectory, AMissingFileIsNamed) {
  try {
    read_tum_file("/nonexistent/lrodom/truth.tum");
    FAIL() << "read a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/lrodom/truth.tum: "), std::string::npos);
  }
}

TEST(TumTrajectory, WrittenPosesReadBackExactly) {
  Trajectory t(3);
  t[0].time_ns = -1'500'000'001;
  t[1].time_ns = 1'780'308'000'123'456'789;
  t[1].position = {0.1, -1234.5678901234567, 1e-7};
  t[1].orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  t[2].time_ns = t[1].time_ns + 1;
  t[2].orientation = Eigen::Quaterniond(0.5, -0.5, 0.5, -0.5);
  std::stringstream file;
  write_tum(file, t);
  const Trajectory back = read_tum(file, "written");
  ASSERT_EQ(back.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(back[k].time_ns, t[k].time_ns);
    EXPECT_EQ(back[k].position, t[k].position);
    EXPECT_TRUE(back[k].orientation.coeffs().isApprox(t[k].orientation.coeffs(), 1e-15));
  }
}

}  // namespace
}  // namespace lrodom::eval
