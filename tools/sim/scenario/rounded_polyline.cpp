#include "tools/sim/scenario/rounded_polyline.hpp"

#include <algorithm>
#include <cmath>

namespace lrodom::sim {
namespace {

// Appends the points after `from` up to and including `to`, at most `spacing` apart; nothing
// when `to` is `from` (two corners' arcs meeting halfway along a short segment), since a
// repeated point is no path. `from` is a copy: callers pass out.back(), which push_back may move.
void add_line(std::vector<Eigen::Vector2d>& out, const Eigen::Vector2d from,
              const Eigen::Vector2d& to, double spacing) {
  const double length = (to - from).norm();
  if (length < 1e-6) return;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / spacing)));
  for (int i = 1; i <= steps; ++i) out.push_back(from + (to - from) * (double(i) / steps));
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::vector<Eigen::Vector2d> round_corners(const std::vector<Eigen::Vector2d>& points,
                                           double radius, double spacing) {
  if (points.size() < 3 || radius <= 0.0) return points;
  std::vector<Eigen::Vector2d> out{points.front()};
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d in = points[i] - points[i - 1];
    const Eigen::Vector2d next = points[i + 1] - points[i];
    const Eigen::Vector2d d1 = in.normalized();
    const Eigen::Vector2d d2 = next.normalized();
    const double turn = std::atan2(cross(d1, d2), d1.dot(d2));  // signed, left positive
    if (std::abs(turn) < 1e-6 || std::abs(turn) > 3.1) {
      // Straight on (nothing to round) or turning back (no arc fits): keep the corner.
      add_line(out, out.back(), points[i], spacing);
      continue;
    }
    const double half_tan = std::tan(std::abs(turn) / 2.0);
    const double tangent = std::min({radius * half_tan, in.norm() / 2.0, next.norm() / 2.0});
    const double r = tangent / half_tan;
    const Eigen::Vector2d arc_start = points[i] - d1 * tangent;
    add_line(out, out.back(), arc_start, spacing);
    const Eigen::Vector2d normal =
        turn > 0.0 ? Eigen::Vector2d(-d1.y(), d1.x()) : Eigen::Vector2d(d1.y(), -d1.x());
    const Eigen::Vector2d centre = arc_start + normal * r;
    const Eigen::Vector2d from_centre = arc_start - centre;
    const int steps = std::max(2, static_cast<int>(std::ceil(r * std::abs(turn) / spacing)));
    for (int k = 1; k <= steps; ++k) {
      const double a = turn * k / steps;
      const Eigen::Vector2d rotated(std::cos(a) * from_centre.x() - std::sin(a) * from_centre.y(),
                                    std::sin(a) * from_centre.x() + std::cos(a) * from_centre.y());
      out.push_back(centre + rotated);
    }
  }
  add_line(out, out.back(), points.back(), spacing);
  return out;
}

}  // namespace lrodom::sim
