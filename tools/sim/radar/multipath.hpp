#pragma once
// Multipath ghosts: a radar wave that bounces off a large flat wall on its way to a target and
// back travels as far as a wave to the target's mirror image behind the wall, so the sensor sees
// a target there. The model mirrors a true target across a vertical face of a box solid (a
// building or wall) when that face is large, both the radar and the target are in front of it,
// and the specular point (where the path radar -> image crosses the face's plane) lies on the
// face. Rounded shapes, the ground and double bounces between walls make no ghosts.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "tools/sim/world/world.hpp"

namespace lrodom::sim {

// A vertical rectangle in the world frame.
struct MirrorWall {
  Eigen::Vector3d center;   // centre of the face
  Eigen::Vector3d normal;   // outward, horizontal, unit
  Eigen::Vector3d tangent;  // horizontal, unit, along the face
  double half_width = 0;    // along tangent
  double half_height = 0;   // along z
};

// The vertical faces of the world's box solids with an area of at least min_area_m2.
std::vector<MirrorWall> find_mirror_walls(const World& world, double min_area_m2);

struct Mirrored {
  Eigen::Vector3d position;  // the image, world frame
  Eigen::Vector3d velocity;  // the image's velocity, world frame
};

// The image of a target at `target` (world) moving with `velocity`, seen from the radar at
// `radar` through `wall`, or nothing when that wall cannot make one: the radar or the target is
// less than 0.1 m in front of its plane, or the specular point misses the face.
std::optional<Mirrored> mirror_through(const MirrorWall& wall, const Eigen::Vector3d& radar,
                                       const Eigen::Vector3d& target,
                                       const Eigen::Vector3d& velocity) noexcept;

}  // namespace lrodom::sim
