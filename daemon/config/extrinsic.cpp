#include "daemon/config/extrinsic.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "daemon/config/yaml_map.hpp"

namespace lrodom::daemon {

Eigen::Isometry3d read_extrinsic(YamlMap& parent, std::string_view key,
                                 const std::optional<Eigen::Isometry3d>& fallback) {
  if (!parent.has(key) && !fallback) parent.fail(parent.path_of(key), "is missing (required)");
  YamlMap e = parent.map(key);
  std::vector<double> t_default;
  std::vector<double> q_default;
  if (fallback) {
    const Eigen::Vector3d t = fallback->translation();
    const Eigen::Quaterniond q(fallback->linear());
    t_default = {t.x(), t.y(), t.z()};
    q_default = {q.w(), q.x(), q.y(), q.z()};
  }
  const std::vector<double> t =
      e.numbers("translation", t_default, {3}, between(-1e4, 1e4, "m"), "a translation");
  const std::vector<double> q =
      e.numbers("rotation_wxyz", q_default, {4}, between(-1.0, 1.0), "a quaternion w, x, y, z");
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1.0) > 1e-3) {
    e.fail(e.path_of("rotation_wxyz"),
           "has norm " + format_number(norm) + ", not allowed (a unit quaternion, norm 1 +- 1e-3)");
  }
  e.finish();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return out;
}

}  // namespace lrodom::daemon
