#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/lio/localizability.hpp"

namespace lrodom::core {
namespace {

// Point constraints of a corridor along x: walls (normals +-y, tilted in x by a plane fit's few
// degrees of noise), a floor (+z), and `facing_x` points on surfaces facing along x. Rotation
// parts: lever arms about all three axes, so that only position can be degenerate.
std::vector<UnitConstraint> corridor(int facing_x) {
  std::vector<UnitConstraint> c;
  const auto add = [&](const Eigen::Vector3d& n, const Eigen::Vector3d& r) {
    UnitConstraint u;
    u.head<3>() = n.normalized();
    u.tail<3>() = r.normalized();
    c.push_back(u);
  };
  for (int i = 0; i < 2000; ++i) {
    const double tilt = 0.05 * std::sin(0.7 * i);  // about 3 deg, both signs
    add({tilt, i % 2 ? 1.0 : -1.0, 0.0}, Eigen::Vector3d::Unit(i % 3));
    add({0.0, 0.0, 1.0}, Eigen::Vector3d::Unit((i + 1) % 3));
  }
  for (int i = 0; i < facing_x; ++i) add({1.0, 0.0, 0.0}, Eigen::Vector3d::UnitZ());
  return c;
}

Eigen::Matrix<double, 6, 6> information_of(const std::vector<UnitConstraint>& c) {
  Eigen::Matrix<double, 6, 6> s = Eigen::Matrix<double, 6, 6>::Zero();
  for (const UnitConstraint& u : c) s += u * u.transpose() / 0.001;
  return s;
}

TEST(Localizability, ASmoothCorridorLeavesItsAxisUndetermined) {
  const std::vector<UnitConstraint> c = corridor(0);
  const Eigen::Matrix<double, 6, 6> s = information_of(c);
  // The tilted wall normals alone give the axis an information of 2000 * 0.05^2 / 2 / 0.001 =
  // 2500 1/m^2 (two and a half points facing it, by that measure), yet none is aligned with it.
  const Localizability l = analyse_localizability(s, c, LocalizabilityConfig{});
  EXPECT_EQ(l.degenerate_directions, 1u);
  EXPECT_NEAR(std::abs(l.position_directions.col(0).x()), 1.0, 1e-6);
  EXPECT_EQ(l.position(0), 0.0);
  EXPECT_NEAR(l.position(1), 2000.0, 100.0);  // the walls, each |n . y| ~ 1
  // The projector removes x and nothing else.
  const Eigen::Matrix<double, 6, 1> along_x =
      (Eigen::Matrix<double, 6, 1>() << 1, 0, 0, 0, 0, 0).finished();
  EXPECT_LT((l.projector * along_x).norm(), 1e-4);  // the tilts couple x and y a little
  for (int k = 1; k < 6; ++k) {
    EXPECT_NEAR((l.projector * Eigen::Matrix<double, 6, 1>::Unit(k)).norm(), 1.0, 1e-4) << k;
  }
}

TEST(Localizability, SurfacesFacingTheAxisDetermineIt) {
  const std::vector<UnitConstraint> c = corridor(25);
  const Localizability l = analyse_localizability(information_of(c), c, LocalizabilityConfig{});
  EXPECT_EQ(l.degenerate_directions, 0u);
  EXPECT_NEAR(l.position.minCoeff(), 25.0, 1.0);
  EXPECT_TRUE(l.projector.isIdentity(1e-12));
}

TEST(Localizability, NoPointsLeaveEveryDirectionUndetermined) {
  const Localizability l =
      analyse_localizability(Eigen::Matrix<double, 6, 6>::Zero(), {}, LocalizabilityConfig{});
  EXPECT_EQ(l.degenerate_directions, 6u);
  EXPECT_LT(l.projector.norm(), 1e-12);
}

}  // namespace
}  // namespace lrodom::core
