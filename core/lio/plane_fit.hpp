#pragma once
// A plane through a point's nearest map points, for the point-to-plane residual.
//
// The plane n . x + d = 0 (|n| = 1) is the least-squares solution of A m = -1 over the
// neighbours (rows of A), n = m / |m|, d = 1 / |m|: FAST-LIO2's fit, which needs no centroid or
// eigen decomposition. It is accepted only when every neighbour lies within max_point_distance_m
// of it; a corner, an edge or vegetation leaves some neighbour farther and gives no residual.
// A plane through the origin (d = 0) cannot be written this way, and one near it is fitted
// with a bias (the algebraic fit's error grows as d shrinks); with map points in the world
// frame only surfaces within centimetres of the world origin are affected.

#include <Eigen/Core>
#include <span>

namespace lrodom::core {

struct Plane {
  Eigen::Vector3d normal;  // unit
  double offset;           // d in n . x + d = 0
  double distance(const Eigen::Vector3d& x) const noexcept { return normal.dot(x) + offset; }
};

// False when there are fewer than 3 neighbours, the fit is singular or not finite, or a
// neighbour lies farther than max_point_distance_m from the plane.
bool fit_plane(std::span<const Eigen::Vector3f> neighbours, double max_point_distance_m,
               Plane& plane) noexcept;

}  // namespace lrodom::core
