#include "tools/sim/motion/path.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lrodom::sim {
namespace {

// Slices per segment: with 5-point Gauss-Legendre on each, the arclength error of a slice is far
// below 1e-12 m for the gentle curves of a vehicle path.
constexpr std::size_t kSlicesPerSegment = 8;

constexpr std::array<double, 5> kGaussNodes{-0.9061798459386640, -0.5384693101056831, 0.0,
                                            0.5384693101056831, 0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights{0.2369268850561891, 0.4786286704993665,
                                              0.5688888888888889, 0.4786286704993665,
                                              0.2369268850561891};

}  // namespace

Path::Path(const std::vector<Eigen::Vector3d>& waypoints) {
  const std::size_t n = waypoints.size();
  if (n < 2) {
    throw std::invalid_argument("path: " + std::to_string(n) +
                                " waypoints given, at least 2 needed");
  }
  std::vector<double> h(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = (waypoints[i + 1] - waypoints[i]).norm();
    if (!(h[i] > 1e-6)) {
      throw std::invalid_argument("path: waypoints " + std::to_string(i) + " and " +
                                  std::to_string(i + 1) + " coincide");
    }
  }

  // Second derivatives m at the knots, natural ends (m = 0); the tridiagonal system is solved by
  // the Thomas algorithm (diagonally dominant, so no pivoting).
  std::vector<Eigen::Vector3d> m(n, Eigen::Vector3d::Zero());
  if (n > 2) {
    const std::size_t k = n - 2;
    std::vector<double> diag(k), upper(k);
    std::vector<Eigen::Vector3d> rhs(k);
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = j + 1;
      diag[j] = 2.0 * (h[i - 1] + h[i]);
      upper[j] = h[i];
      rhs[j] = 6.0 * ((waypoints[i + 1] - waypoints[i]) / h[i] -
                      (waypoints[i] - waypoints[i - 1]) / h[i - 1]);
    }
    for (std::size_t j = 1; j < k; ++j) {
      const double w = h[j] / diag[j - 1];  // sub-diagonal of row j is h[j]
      diag[j] -= w * upper[j - 1];
      rhs[j] -= w * rhs[j - 1];
    }
    m[k] = rhs[k - 1] / diag[k - 1];
    for (std::size_t j = k - 1; j-- > 0;) m[j + 1] = (rhs[j] - upper[j] * m[j + 2]) / diag[j];
  }

  double u = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Segment seg;
    seg.u0 = u;
    seg.h = h[i];
    seg.c0 = waypoints[i];
    seg.c1 = (waypoints[i + 1] - waypoints[i]) / h[i] - h[i] * (2.0 * m[i] + m[i + 1]) / 6.0;
    seg.c2 = m[i] / 2.0;
    seg.c3 = (m[i + 1] - m[i]) / (6.0 * h[i]);
    segments_.push_back(seg);
    u += h[i];
  }

  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const double dx = segments_[i].h / static_cast<double>(kSlicesPerSegment);
    for (std::size_t j = 0; j < kSlicesPerSegment; ++j) {
      const double x0 = dx * static_cast<double>(j);
      slices_.push_back({i, x0, length_});
      length_ += arclength(segments_[i], x0, x0 + dx);
    }
  }
}

double Path::arclength(const Segment& seg, double xa, double xb) const noexcept {
  const double half = 0.5 * (xb - xa);
  const double mid = 0.5 * (xa + xb);
  double sum = 0.0;
  for (std::size_t i = 0; i < kGaussNodes.size(); ++i) {
    const double x = mid + half * kGaussNodes[i];
    sum += kGaussWeights[i] * (seg.c1 + x * (2.0 * seg.c2 + 3.0 * x * seg.c3)).norm();
  }
  return half * sum;
}

PathPoint Path::at(double s) const noexcept {
  s = std::clamp(s, 0.0, length_);
  const auto next = std::upper_bound(slices_.begin(), slices_.end(), s,
                                     [](double v, const Slice& sl) { return v < sl.s0; });
  const Slice& slice = *(next - 1);
  const Segment& seg = segments_[slice.segment];
  const double x_end = next == slices_.end() || next->segment != slice.segment ? seg.h : next->x0;

  // Newton on arclength(x0, x) = s - s0; its derivative is |p'(x)| > 0, and the start (the chord
  // fraction) is close, so a few steps reach machine precision.
  const double slice_len = next == slices_.end() ? length_ - slice.s0 : next->s0 - slice.s0;
  double x = slice.x0 + (x_end - slice.x0) * (slice_len > 0.0 ? (s - slice.s0) / slice_len : 0.0);
  for (int iter = 0; iter < 8; ++iter) {
    const double speed = (seg.c1 + x * (2.0 * seg.c2 + 3.0 * x * seg.c3)).norm();
    const double step = (arclength(seg, slice.x0, x) - (s - slice.s0)) / speed;
    x = std::clamp(x - step, slice.x0, x_end);
    if (std::abs(step) < 1e-14 * seg.h) break;
  }

  const Eigen::Vector3d d1 = seg.c1 + x * (2.0 * seg.c2 + 3.0 * x * seg.c3);
  const Eigen::Vector3d d2 = 2.0 * seg.c2 + 6.0 * x * seg.c3;
  const double inv_speed = 1.0 / d1.norm();
  PathPoint p;
  p.position = seg.c0 + x * (seg.c1 + x * (seg.c2 + x * seg.c3));
  p.tangent = d1 * inv_speed;
  // d/ds of d1/|d1| with ds = |d1| du: the part of d2 normal to the tangent, over |d1|^2.
  p.curvature = (d2 - p.tangent * p.tangent.dot(d2)) * inv_speed * inv_speed;
  return p;
}

}  // namespace lrodom::sim
