#pragma once
// The one degree-to-radian factor the simulator's configs and models share.

#include <numbers>

namespace lrodom::sim {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace lrodom::sim
