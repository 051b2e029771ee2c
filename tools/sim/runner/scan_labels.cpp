#include "tools/sim/runner/scan_labels.hpp"

#include <algorithm>
#include <cmath>

#include "tools/sim/scene/moving_objects.hpp"

namespace lrodom::sim {

ScanLabeler::ScanLabeler(TextOutput& out, const Eigen::Isometry3d& radar_from_lidar,
                         double radar_half_fov_rad)
    : out_(out), radar_from_lidar_(radar_from_lidar), radar_half_fov_rad_(radar_half_fov_rad) {
  out_.print(
      "scan,first_ns,last_ns,partial,rays,deleted_rays,returns,surface_rays,smoke_lost,"
      "smoke_returns,affected_fraction,degraded,moving_hits");
  for (std::size_t i = 0; i < kSectors; ++i) out_.print(",sector%zu", i);
  for (std::size_t i = 0; i < kSectors; ++i) out_.print(",radar_sector%zu", i);
  out_.print("\n");
}

void ScanLabeler::add_packet(const LidarSimulator& lidar, std::span<const RayTruth> truth,
                             bool deleted) {
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const RayTruth& ray = truth[i];
    const double azimuth = lidar.azimuth_deg(ray.time_ns);
    // The head turns one way only: a smaller azimuth than the last firing's is the wrap. The
    // run's first scan is whole only when it starts at azimuth 0.
    if (previous_azimuth_ < 0.0) first_scan_partial_ = azimuth > kWholeTurnStartDeg;
    if (azimuth < previous_azimuth_) {
      write(scans_ == 0 && first_scan_partial_);
      scan_ = Scan{};
    }
    previous_azimuth_ = azimuth;
    if (scan_.rays == 0) scan_.first_ns = ray.time_ns;
    scan_.last_ns = ray.time_ns;
    ++scan_.rays;
    scan_.deleted_rays += deleted;
    scan_.returns +=
        ray.outcome == RayOutcome::kReturned || ray.outcome == RayOutcome::kSmokeReturn;
    const bool surface = ray.distance_m > 0.0f;
    scan_.moving_hits += surface && MovingObjects::is_moving_id(ray.primitive_id);
    scan_.smoke.count(surface, ray.smoke);
    const auto sector = std::min(kSectors - 1, static_cast<std::size_t>(azimuth / 45.0));
    scan_.sectors[sector].count(surface, ray.smoke);
    if (surface) {
      // Record i fires laser i % 16 (two sequences of the 16 lasers per block).
      const Eigen::Vector3d in_lidar =
          ray.distance_m * vlp16_beam_direction(kVlp16ElevationDeg[i % kVlp16Lasers], azimuth);
      const Eigen::Vector3d in_radar = radar_from_lidar_ * in_lidar;
      const double radar_azimuth = std::atan2(in_radar.y(), in_radar.x());
      const double u = (radar_azimuth + radar_half_fov_rad_) / (2.0 * radar_half_fov_rad_);
      if (u >= 0.0 && u < 1.0) {
        scan_.radar_sectors[static_cast<std::size_t>(u * kSectors)].count(true, ray.smoke);
      }
    }
  }
}

void ScanLabeler::finish() {
  if (scan_.rays > 0) write(true);
}

void ScanLabeler::write(bool partial) {
  const bool degraded = scan_.smoke.degraded();
  out_.print("%llu,%lld,%lld,%d,%u,%u,%u,%u,%u,%u,%.4f,%d,%u",
             static_cast<unsigned long long>(scans_), static_cast<long long>(scan_.first_ns),
             static_cast<long long>(scan_.last_ns), partial ? 1 : 0, scan_.rays, scan_.deleted_rays,
             scan_.returns, scan_.smoke.surface_rays, scan_.smoke.lost, scan_.smoke.early_returns,
             scan_.smoke.affected_fraction(), degraded ? 1 : 0, scan_.moving_hits);
  for (const ScanSmokeCounts& s : scan_.sectors) out_.print(",%.4f", s.affected_fraction());
  for (const ScanSmokeCounts& s : scan_.radar_sectors) out_.print(",%.4f", s.affected_fraction());
  out_.print("\n");
  ++scans_;
  degraded_ += degraded;
}

}  // namespace lrodom::sim
