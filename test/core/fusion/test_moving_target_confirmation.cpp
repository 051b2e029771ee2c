// Moving radar targets confirmed across cycles, on hand-placed targets.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "core/fusion/moving_target_confirmation.hpp"

namespace {

using namespace lrodom::core;

CycleTarget at(float x, float y, std::uint32_t cycle) {
  CycleTarget t;
  t.target.xy = {x, y};
  t.target.covariance = Eigen::Matrix2f::Identity();
  t.cycle = cycle;
  return t;
}

std::vector<std::pair<float, float>> positions(std::span<const DynamicTarget> targets) {
  std::vector<std::pair<float, float>> out;
  for (const DynamicTarget& t : targets) out.emplace_back(t.xy.x(), t.xy.y());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(MovingTargetConfirmation, KeepsTargetsWithAPartnerFromAnotherCycle) {
  std::array<CycleTarget, 7> pooled{
      at(10.0f, 0.0f, 0),   // partner: (10.5, 0.3) of cycle 1, 0.583 m away
      at(10.5f, 0.3f, 1),   // partner: the one above
      at(20.0f, 5.0f, 0),   // only a target of its own cycle near it
      at(20.2f, 5.0f, 0),   //   (same cycle: no confirmation)
      at(-3.0f, 4.0f, 2),   // partner at exactly the radius: not confirmed (strict)
      at(-3.0f, 4.75f, 3),  //   (0.75 m, exact in binary)
      at(-3.0f, -4.0f, 2),  // near in x (the sort's window) but 8 m away in y
  };
  std::array<DynamicTarget, 7> out{};
  const std::size_t n = confirm_across_cycles(pooled, 0.75f, out);
  EXPECT_EQ(positions({out.data(), n}),
            (std::vector<std::pair<float, float>>{{10.0f, 0.0f}, {10.5f, 0.3f}}));
  // The covariance travels with the target.
  EXPECT_TRUE(out[0].covariance.isIdentity());
}

TEST(MovingTargetConfirmation, FindsPartnersOnBothSidesOfTheSortedOrder) {
  // The partner of the middle target lies before it in x for one and after it for the other.
  std::array<CycleTarget, 3> pooled{at(5.0f, 0.0f, 7), at(4.6f, 0.1f, 8), at(5.4f, -0.1f, 8)};
  std::array<DynamicTarget, 3> out{};
  EXPECT_EQ(confirm_across_cycles(pooled, 0.5f, out), 3u);
}

TEST(MovingTargetConfirmation, StopsAtTheOutputCapacityAndOffWithoutARadius) {
  std::array<CycleTarget, 4> pooled{at(0.0f, 0.0f, 0), at(0.1f, 0.0f, 1), at(0.2f, 0.0f, 0),
                                    at(0.3f, 0.0f, 1)};
  std::array<DynamicTarget, 2> small{};
  EXPECT_EQ(confirm_across_cycles(pooled, 1.0f, small), 2u);
  std::array<DynamicTarget, 4> out{};
  EXPECT_EQ(confirm_across_cycles(pooled, 0.0f, out), 0u);
  EXPECT_EQ(confirm_across_cycles({}, 1.0f, out), 0u);
}

}  // namespace
