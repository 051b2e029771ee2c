#include "tools/sim/runner/truth_pass.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "tools/sim/motion/tum_writer.hpp"
#include "tools/sim/runner/text_output.hpp"

namespace lrodom::sim {
namespace {

core::TimeNs period_of(double rate_hz) { return std::llround(1e9 / rate_hz); }

const char* kind_name(ObjectKind kind) noexcept {
  return kind == ObjectKind::kCar ? "car" : "pedestrian";
}

}  // namespace

TruthPassSummary write_truth(const Scenario& scenario, const std::string& tum_path,
                             const std::string& labels_dir) {
  TruthPassSummary summary;
  {
    std::ofstream tum(tum_path, std::ios::binary | std::ios::trunc);
    if (!tum) throw std::runtime_error(tum_path + ": " + std::strerror(errno));
    tum << "# lrodom-sim ground truth, body (IMU) frame in the world frame: t x y z qx qy qz qw\n";
    const core::TimeNs period = period_of(scenario.groundtruth_rate_hz);
    for (core::TimeNs t = scenario.start_ns; t <= scenario.end_ns; t += period) {
      const BodyState s = scenario.trajectory.state(t);
      write_tum(tum, t, s.position, s.orientation);
      ++summary.poses;
    }
    tum.flush();
    if (!tum) throw std::runtime_error(tum_path + ": " + std::strerror(errno));
  }

  TextOutput objects(labels_dir + "/objects.csv");
  objects.print(
      "t_ns,object,kind,center_x,center_y,center_z,length,width,height,yaw_rad,vx,vy,vz,"
      "yaw_rate\n");
  const std::size_t count = scenario.objects.objects().size();
  const core::TimeNs period = period_of(scenario.object_label_rate_hz);
  for (core::TimeNs t = scenario.start_ns; count > 0 && t <= scenario.end_ns; t += period) {
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t id = MovingObjects::id_of(i);
      const ObjectState s = *scenario.objects.box_at(id, t);
      const OrientedBox& b = s.box;
      objects.print("%lld,%u,%s,%.4f,%.4f,%.4f,%.3f,%.3f,%.3f,%.6f,%.4f,%.4f,%.4f,%.5f\n",
                    static_cast<long long>(t), id, kind_name(scenario.objects.objects()[i].kind()),
                    b.center.x(), b.center.y(), b.center.z(), 2.0 * b.half_size.x(),
                    2.0 * b.half_size.y(), 2.0 * b.half_size.z(), s.yaw, s.velocity.x(),
                    s.velocity.y(), s.velocity.z(), s.yaw_rate);
      ++summary.object_lines;
    }
  }
  objects.close();
  return summary;
}

}  // namespace lrodom::sim
