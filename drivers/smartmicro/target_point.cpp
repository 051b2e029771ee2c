#include "drivers/smartmicro/target_point.hpp"

#include <cmath>

namespace lrodom::drivers::smartmicro {

core::RadarPoint to_radar_point(const TargetPartA& a, const TargetPartB& b,
                                bool flip_azimuth) noexcept {
  const float azimuth = flip_azimuth ? -a.azimuth_rad : a.azimuth_rad;
  const float horizontal_range = a.range_m * std::cos(b.elevation_rad);
  core::RadarPoint p;
  p.x = horizontal_range * std::cos(azimuth);
  p.y = horizontal_range * std::sin(azimuth);
  p.z = a.range_m * std::sin(b.elevation_rad);
  p.range_m = a.range_m;
  p.azimuth_rad = azimuth;
  p.elevation_rad = b.elevation_rad;
  p.radial_speed_mps = a.radial_speed_mps;
  p.rcs_dbsm = b.rcs_dbsm;
  p.snr_db = b.power_db - b.noise_db;
  return p;
}

}  // namespace lrodom::drivers::smartmicro
