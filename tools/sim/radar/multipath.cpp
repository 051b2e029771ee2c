#include "tools/sim/radar/multipath.hpp"

#include <cmath>
#include <variant>

namespace lrodom::sim {

std::vector<MirrorWall> find_mirror_walls(const World& world, double min_area_m2) {
  std::vector<MirrorWall> walls;
  for (const Solid& solid : world.solids()) {
    const auto* box = std::get_if<OrientedBox>(&solid.shape);
    if (box == nullptr) continue;
    const Eigen::Vector3d c = box->center.cast<double>();
    const Eigen::Vector3d h = box->half_size.cast<double>();
    const Eigen::Vector3d ax(box->cos_yaw, box->sin_yaw, 0.0);
    const Eigen::Vector3d ay(-static_cast<double>(box->sin_yaw), box->cos_yaw, 0.0);
    // Faces normal to the box x axis span its y extent, and the other way round.
    const struct {
      Eigen::Vector3d normal, tangent;
      double depth, half_width;
    } faces[] = {{ax, ay, h.x(), h.y()},
                 {-ax, ay, h.x(), h.y()},
                 {ay, ax, h.y(), h.x()},
                 {-ay, ax, h.y(), h.x()}};
    for (const auto& f : faces) {
      if (4.0 * f.half_width * h.z() < min_area_m2) continue;
      walls.push_back({c + f.depth * f.normal, f.normal, f.tangent, f.half_width, h.z()});
    }
  }
  return walls;
}

std::optional<Mirrored> mirror_through(const MirrorWall& wall, const Eigen::Vector3d& radar,
                                       const Eigen::Vector3d& target,
                                       const Eigen::Vector3d& velocity) noexcept {
  constexpr double kMinClearance = 0.1;  // m; a point on the face would mirror onto itself
  const double radar_height = wall.normal.dot(radar - wall.center);
  const double target_height = wall.normal.dot(target - wall.center);
  if (radar_height < kMinClearance || target_height < kMinClearance) return std::nullopt;
  const Eigen::Vector3d image = target - 2.0 * target_height * wall.normal;
  // The path radar -> image crosses the plane at this fraction of its length.
  const double s = radar_height / (radar_height + target_height);
  const Eigen::Vector3d specular = radar + s * (image - radar);
  const Eigen::Vector3d on_face = specular - wall.center;
  if (std::abs(on_face.dot(wall.tangent)) > wall.half_width ||
      std::abs(on_face.z()) > wall.half_height) {
    return std::nullopt;
  }
  return Mirrored{image, velocity - 2.0 * velocity.dot(wall.normal) * wall.normal};
}

}  // namespace lrodom::sim
