// RMSE, mean, median and max of lists small enough to check by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "tools/eval/error_statistics.hpp"

namespace lrodom::eval {
namespace {

TEST(ErrorStatistics, OfTwo) {
  const ErrorStatistics s = error_statistics({3.0, 4.0});
  EXPECT_EQ(s.count, 2u);
  EXPECT_DOUBLE_EQ(s.rmse, std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(s.mean, 3.5);
  EXPECT_DOUBLE_EQ(s.median, 3.5);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
}

TEST(ErrorStatistics, MedianOfUnsortedOddAndEvenCounts) {
  const ErrorStatistics odd = error_statistics({5.0, 1.0, 3.0});
  EXPECT_DOUBLE_EQ(odd.median, 3.0);
  EXPECT_DOUBLE_EQ(odd.mean, 3.0);
  EXPECT_DOUBLE_EQ(odd.rmse, std::sqrt(35.0 / 3.0));
  EXPECT_DOUBLE_EQ(odd.max, 5.0);
  EXPECT_DOUBLE_EQ(error_statistics({9.0, 2.0, 7.0, 4.0}).median, 5.5);
}

TEST(ErrorStatistics, NoneAreUndefined) {
  const ErrorStatistics s = error_statistics({});
  EXPECT_EQ(s.count, 0u);
  EXPECT_TRUE(std::isnan(s.rmse));
  EXPECT_TRUE(std::isnan(s.mean));
  EXPECT_TRUE(std::isnan(s.median));
  EXPECT_TRUE(std::isnan(s.max));
}

}  // namespace
}  // namespace lrodom::eval
