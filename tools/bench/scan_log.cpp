#include "tools/bench/scan_log.hpp"

#include <stdexcept>

namespace lrodom::bench {

ScanLog::ScanLog(const std::string& path) : path_(path) {
  if (path.empty()) return;
  file_.reset(std::fopen(path.c_str(), "w"));
  if (!file_) throw std::runtime_error(path + ": cannot be written");
  std::fputs(
      "time_s,valid,mode,status,iterations,lidar_points,effective_points,effective_radar_points,"
      "velocity_updates,min_position_information,degenerate_directions,position_localizability,"
      "body_vx,body_vy,body_vz\n",
      file_.get());
}

void ScanLog::write(core::TimeNs time_ns, const core::LioOutput& out) {
  if (!file_) return;
  std::fprintf(file_.get(), "%.6f,%d,%d,%u,%d,%u,%u,%u,%u,%.6g,%u,%.1f,%.4f,%.4f,%.4f\n",
               1e-9 * static_cast<double>(time_ns), out.valid ? 1 : 0, static_cast<int>(out.mode),
               out.status, out.iterations, out.lidar_points, out.effective_points,
               out.effective_radar_points, out.velocity_updates, out.min_position_information,
               out.degenerate_directions, out.position_localizability.minCoeff(),
               out.body_velocity.x(), out.body_velocity.y(), out.body_velocity.z());
}

}  // namespace lrodom::bench
