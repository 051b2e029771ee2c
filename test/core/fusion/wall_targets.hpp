#pragma once
// The radar points the degeneracy tests place on their wall (the plane x = 10 in the LiDAR
// frame): 12 points at y = +-2 .. +-7, z = 0.3, 0.05 m in front of it; sector 0 on the right
// (y < 0), 1 on the left.

#include <vector>

#include "core/fusion/degeneracy_detector.hpp"

namespace lrodom::test {

inline std::vector<core::StaticTarget> targets_on_wall() {
  std::vector<core::StaticTarget> t;
  for (int k = 2; k <= 7; ++k) {
    for (int sign : {-1, 1}) {
      t.push_back(
          core::StaticTarget{{9.95f, static_cast<float>(sign * k), 0.3f}, sign < 0 ? 0 : 1});
    }
  }
  return t;
}

}  // namespace lrodom::test
