#include "core/lio/plane_fit.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace lrodom::core {

bool fit_plane(std::span<const Eigen::Vector3f> neighbours, double max_point_distance_m,
               Plane& plane) noexcept {
  if (neighbours.size() < 3) return false;
  // Normal equations of A m = -1: (A^T A) m = -A^T 1; 3 x 3, so LDLT is exact enough and cheap.
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& q : neighbours) {
    const Eigen::Vector3d x = q.cast<double>();
    ata += x * x.transpose();
    atb -= x;
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(ata);
  // Collinear or coincident neighbours leave A^T A singular: no plane.
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-10)) return false;
  const Eigen::Vector3d m = ldlt.solve(atb);
  const double norm = m.norm();
  if (!std::isfinite(norm) || !(norm > 1e-12)) return false;
  plane.normal = m / norm;
  plane.offset = 1.0 / norm;
  for (const Eigen::Vector3f& q : neighbours) {
    if (!(std::abs(plane.distance(q.cast<double>())) <= max_point_distance_m)) return false;
  }
  return true;
}

}  // namespace lrodom::core
