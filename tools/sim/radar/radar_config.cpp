#include "tools/sim/radar/radar_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lrodom::sim {

std::size_t max_targets_on_bus(std::uint32_t bit_rate_bps, double cycle_rate_hz,
                               double bus_share) noexcept {
  if (!(cycle_rate_hz > 0.0) || !(bus_share > 0.0)) return 0;
  const double frames = std::floor(bus_share * static_cast<double>(bit_rate_bps) / cycle_rate_hz /
                                   static_cast<double>(kWorstCaseTargetFrameBits));
  if (frames < 3.0) return 0;
  const double targets = std::floor((frames - 3.0) / 2.0);
  return targets >= 255.0 ? 255 : static_cast<std::size_t>(targets);
}

namespace {

void require(bool ok, const char* field, double value, const char* allowed) {
  if (!ok) {
    throw std::invalid_argument(std::string("radar.") + field + ": " + std::to_string(value) +
                                " is not allowed (" + allowed + ")");
  }
}

}  // namespace

void validate(const RadarConfig& c) {
  require(c.cycle_rate_hz > 0.0 && c.cycle_rate_hz <= 1000.0, "cycle_rate_hz", c.cycle_rate_hz,
          "0 < rate <= 1000 Hz");
  require(c.azimuth_half_fov_rad > 0.0 && c.azimuth_half_fov_rad < 81.0 * kDegToRad,
          "azimuth_half_fov_rad", c.azimuth_half_fov_rad,
          "0 < half FoV < 81 deg, the azimuth field's range");
  require(c.elevation_half_fov_rad > 0.0 && c.elevation_half_fov_rad < 20.0 * kDegToRad,
          "elevation_half_fov_rad", c.elevation_half_fov_rad,
          "0 < half FoV < 20 deg, the elevation field's range");
  require(c.min_range_m >= 0.0, "min_range_m", c.min_range_m, ">= 0");
  require(c.max_range_m > c.min_range_m && c.max_range_m <= 327.0, "max_range_m", c.max_range_m,
          "above min_range_m and at most 327 m, the range field's span");
  require(c.azimuth_rays >= 1 && c.azimuth_rays <= 4096, "azimuth_rays", c.azimuth_rays, "1..4096");
  require(c.elevation_rays >= 1 && c.elevation_rays <= 4096, "elevation_rays", c.elevation_rays,
          "1..4096");
  require(c.bus_share > 0.0 && c.bus_share <= 1.0, "bus_share", c.bus_share, "0 < share <= 1");
  require(c.range_resolution_m > 0.0 && c.range_resolution_m <= 10.0, "range_resolution_m",
          c.range_resolution_m, "0 < r <= 10 m");
  require(c.doppler_resolution_mps > 0.0 && c.doppler_resolution_mps <= 10.0,
          "doppler_resolution_mps", c.doppler_resolution_mps, "0 < v <= 10 m/s");
  const std::size_t bus_limit =
      max_targets_on_bus(c.bus_bit_rate_bps, c.cycle_rate_hz, c.bus_share);
  if (c.max_targets > bus_limit) {
    throw std::invalid_argument("radar.max_targets: " + std::to_string(c.max_targets) +
                                " is more than the bus carries per cycle (at most " +
                                std::to_string(bus_limit) + " at this bit rate, rate and share)");
  }
  require(c.base_id <= 0x7FF - 255, "base_id", c.base_id, "an 11-bit id at most 0x700");
  const auto fraction_ok = [](double f) { return f >= 0.0 && f <= 0.5; };
  require(fraction_ok(c.clutter_fraction), "clutter_fraction", c.clutter_fraction, "0..0.5");
  require(fraction_ok(c.ghost_fraction), "ghost_fraction", c.ghost_fraction, "0..0.5");
  require(c.range_sigma_per_m >= 0.0, "range_sigma_per_m", c.range_sigma_per_m, ">= 0");
  require(c.azimuth_sigma_rad >= 0.0, "azimuth_sigma_rad", c.azimuth_sigma_rad, ">= 0");
  require(c.elevation_sigma_rad >= 0.0, "elevation_sigma_rad", c.elevation_sigma_rad, ">= 0");
  require(c.radial_speed_sigma_mps >= 0.0, "radial_speed_sigma_mps", c.radial_speed_sigma_mps,
          ">= 0");
  require(c.rcs_sigma_db >= 0.0, "rcs_sigma_db", c.rcs_sigma_db, ">= 0");
  require(c.clutter_max_speed_mps >= 0.0, "clutter_max_speed_mps", c.clutter_max_speed_mps, ">= 0");
  require(c.frame_ready_delay_ns >= 0, "frame_ready_delay_ns",
          static_cast<double>(c.frame_ready_delay_ns), ">= 0");
}

}  // namespace lrodom::sim
