#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "tools/sim/motion/tum_writer.hpp"

namespace lrodom::sim {
namespace {

TEST(TumWriter, WritesOneParsableLinePerPose) {
  std::ostringstream out;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  write_tum(out, 1'700'000'000'123'456'789, {1.5, -2.25, 0.125}, q);
  write_tum(out, 5, {0, 0, 0}, Eigen::Quaterniond::Identity());
  write_tum(out, -1'500'000'000, {0, 0, 0}, Eigen::Quaterniond::Identity());

  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  std::istringstream fields(line);
  std::string time;
  double x, y, z, qx, qy, qz, qw;
  fields >> time >> x >> y >> z >> qx >> qy >> qz >> qw;
  ASSERT_FALSE(fields.fail());
  EXPECT_EQ(time, "1700000000.123456789");
  EXPECT_DOUBLE_EQ(x, 1.5);
  EXPECT_DOUBLE_EQ(y, -2.25);
  EXPECT_DOUBLE_EQ(z, 0.125);
  EXPECT_NEAR(qx, q.x(), 1e-9);
  EXPECT_NEAR(qy, q.y(), 1e-9);
  EXPECT_NEAR(qz, q.z(), 1e-9);
  EXPECT_NEAR(qw, q.w(), 1e-9);

  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line,
            "0.000000005 0.000000 0.000000 0.000000 0.000000000 0.000000000 0.000000000 "
            "1.000000000");
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line.substr(0, line.find(' ')), "-1.500000000");
  EXPECT_FALSE(std::getline(in, line));
}

}  // namespace
}  // namespace lrodom::sim
