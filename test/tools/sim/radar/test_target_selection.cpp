#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "tools/sim/radar/target_selection.hpp"

namespace lrodom::sim {
namespace {

TEST(TargetSelection, PowerFollowsTheRadarEquation) {
  // Doubling the range costs 40 log10(2) = 12.04 dB; +10 dBsm gives +10 dB.
  EXPECT_NEAR(received_power_db(0.0, 1.0, 160.0), 160.0, 1e-12);
  EXPECT_NEAR(received_power_db(0.0, 10.0, 160.0), 120.0, 1e-12);
  EXPECT_NEAR(received_power_db(10.0, 20.0, 160.0), 160.0 + 10.0 - 52.0412, 1e-3);
}

TEST(TargetSelection, PicksDistinctIndicesInOrder) {
  std::mt19937_64 rng(3);
  std::vector<double> power(50);
  for (std::size_t i = 0; i < power.size(); ++i) power[i] = 100.0 + static_cast<double>(i % 7);
  std::vector<std::pair<double, std::size_t>> keys;
  std::vector<std::size_t> chosen;
  select_weighted(power, 20, rng, keys, chosen);
  ASSERT_EQ(chosen.size(), 20u);
  EXPECT_TRUE(std::is_sorted(chosen.begin(), chosen.end()));
  EXPECT_EQ(std::adjacent_find(chosen.begin(), chosen.end()), chosen.end());
  select_weighted(power, 80, rng, keys, chosen);
  EXPECT_EQ(chosen.size(), 50u);
  select_weighted({}, 5, rng, keys, chosen);
  EXPECT_TRUE(chosen.empty());
}

TEST(TargetSelection, DrawsInProportionToPower) {
  // Two candidates 10 dB apart, one pick: the strong one wins with probability 10 / 11.
  std::mt19937_64 rng(11);
  const std::vector<double> power{90.0, 100.0};
  std::vector<std::pair<double, std::size_t>> keys;
  std::vector<std::size_t> chosen;
  int strong = 0;
  constexpr int kDraws = 20000;
  for (int i = 0; i < kDraws; ++i) {
    select_weighted(power, 1, rng, keys, chosen);
    ASSERT_EQ(chosen.size(), 1u);
    strong += chosen[0] == 1 ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(strong) / kDraws, 10.0 / 11.0, 0.01);
}

}  // namespace
}  // namespace lrodom::sim
