#include "core/fusion/radar_sectors.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace lrodom::core {

RadarSectors::RadarSectors(const SectorLayout& layout) : layout_(layout) {
  if (layout.sectors < 1 || layout.sectors > kMaxRadarSectors) {
    throw std::invalid_argument("selector.sectors: must be 1..16");
  }
  if (!(layout.half_fov_rad > 0.0) || !(layout.half_fov_rad < 0.5 * std::numbers::pi - 1e-6)) {
    throw std::invalid_argument("selector.radar_half_fov: must be in (0, 90) deg");
  }
  count_ = layout.sectors;
  const double width = 2.0 * layout.half_fov_rad / static_cast<double>(count_);
  for (std::size_t i = 0; i <= count_; ++i) {
    tan_border_[i] =
        static_cast<float>(std::tan(-layout.half_fov_rad + width * static_cast<double>(i)));
  }
}

}  // namespace lrodom::core
