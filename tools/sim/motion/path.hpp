#pragma once
// A smooth path through waypoints, parametrised by arclength.
//
// The curve is a natural cubic spline through the waypoints over chord-length knots: it passes
// through every waypoint and is C2 (continuous curvature), which the IMU needs, since a jump in
// curvature is a jump in acceleration. (Catmull-Rom, centripetal or not, is only C1.) Arclength is
// integrated numerically (Gauss-Legendre, error near machine precision) and inverted by Newton, so
// the position, unit tangent and curvature at arclength s are exact derivatives of one function.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace lrodom::sim {

struct PathPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitX();   // dp/ds, unit length
  Eigen::Vector3d curvature = Eigen::Vector3d::Zero();  // d2p/ds2, normal to the tangent
};

class Path {
 public:
  // At least two waypoints, no two consecutive ones equal; throws std::invalid_argument otherwise.
  explicit Path(const std::vector<Eigen::Vector3d>& waypoints);

  double length() const noexcept { return length_; }

  // s is clamped to [0, length()].
  PathPoint at(double s) const noexcept;

 private:
  // One spline piece: p(x) = c0 + c1 x + c2 x^2 + c3 x^3, x = u - u0 in [0, h].
  struct Segment {
    double u0 = 0.0;
    double h = 0.0;
    Eigen::Vector3d c0, c1, c2, c3;
  };
  // The arclength at the start of a slice of a segment, for the inversion s -> u.
  struct Slice {
    std::size_t segment = 0;
    double x0 = 0.0;  // local parameter where the slice starts
    double s0 = 0.0;  // arclength there
  };

  double arclength(const Segment& seg, double xa, double xb) const noexcept;

  std::vector<Segment> segments_;
  std::vector<Slice> slices_;
  double length_ = 0.0;
};

}  // namespace lrodom::sim
