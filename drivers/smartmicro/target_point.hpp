#pragma once
// Turns one target's two decoded parts into a RadarPoint in the radar frame (x forward, y left,
// z up).

#include "core/common/radar_scan.hpp"
#include "drivers/smartmicro/target_list_decoder.hpp"

namespace lrodom::drivers::smartmicro {

// `flip_azimuth` negates the azimuth first, for a sensor mounted upside down or configured to
// report azimuth positive to the right; the point's azimuth is then the flipped one.
core::RadarPoint to_radar_point(const TargetPartA& a, const TargetPartB& b,
                                bool flip_azimuth) noexcept;

}  // namespace lrodom::drivers::smartmicro
