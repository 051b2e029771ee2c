#pragma once
// Equal azimuth sectors across the radar's field of view, in the radar frame. Sector 0 is the
// rightmost (azimuth is positive to the left, counter-clockwise seen from above).
//
// The field of view is narrower than 180 deg, so inside it x > 0 and the azimuth grows with
// y / x: a point's sector is found by comparing y / x with the tangents of the sector borders,
// with no atan2 per point (this runs for every LiDAR point in sector mode).

#include <array>
#include <cstddef>
#include <cstdint>
#include <numbers>

namespace lrodom::core {

inline constexpr std::size_t kMaxRadarSectors = 16;

struct SectorLayout {
  std::uint8_t sectors = 8;        // 1 .. kMaxRadarSectors
  // The azimuth span is +-half_fov; must be < 90 deg.
  double half_fov_rad = 50.0 * std::numbers::pi / 180.0;
};

class RadarSectors {
 public:
  // Throws std::invalid_argument on a layout outside the limits above (configuration time).
  explicit RadarSectors(const SectorLayout& layout);

  // Sector of a direction (x, y) in the radar frame, or -1 outside the field of view.
  std::int32_t sector_of(float x, float y) const noexcept {
    if (!(x > 0.0f)) return -1;
    const float t = y / x;
    if (t < tan_border_[0] || t > tan_border_[count_]) return -1;
    std::int32_t s = 0;
    while (s + 1 < static_cast<std::int32_t>(count_) && t >= tan_border_[s + 1]) ++s;
    return s;
  }

  std::size_t count() const noexcept { return count_; }
  const SectorLayout& layout() const noexcept { return layout_; }

 private:
  SectorLayout layout_;
  std::size_t count_ = 0;
  std::array<float, kMaxRadarSectors + 1> tan_border_{};  // border i at -half_fov + i * width
};

}  // namespace lrodom::core
