#pragma once
// A polyline with its corners replaced by circular arcs, sampled densely: fed to the path spline,
// such points make it follow straight lanes and round bends closely, where a spline through the
// bare corner points would bulge outwards past them.

#include <Eigen/Core>
#include <vector>

namespace lrodom::sim {

// Points of the rounded polyline at most `spacing` apart (2-D). Each interior corner becomes an
// arc of `radius`, shrunk where the adjacent segments are too short to hold it (its tangent
// points stay within half of each segment). The ends stay where they are.
std::vector<Eigen::Vector2d> round_corners(const std::vector<Eigen::Vector2d>& points,
                                           double radius, double spacing);

}  // namespace lrodom::sim
