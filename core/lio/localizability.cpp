#include "core/lio/localizability.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace lrodom::core {

Localizability analyse_localizability(const Eigen::Matrix<double, 6, 6>& information,
                                      std::span<const UnitConstraint> constraints,
                                      const LocalizabilityConfig& config) noexcept {
  Localizability out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> position(information.topLeftCorner<3, 3>());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> rotation(
      information.bottomRightCorner<3, 3>());
  if (position.info() == Eigen::Success) out.position_directions = position.eigenvectors();
  if (rotation.info() == Eigen::Success) out.rotation_directions = rotation.eigenvectors();
  for (const UnitConstraint& c : constraints) {
    const Eigen::Vector3d p = (out.position_directions.transpose() * c.head<3>()).cwiseAbs();
    const Eigen::Vector3d r = (out.rotation_directions.transpose() * c.tail<3>()).cwiseAbs();
    for (int k = 0; k < 3; ++k) {
      if (p(k) >= config.min_alignment) out.position(k) += p(k);
      if (r(k) >= config.min_alignment) out.rotation(k) += r(k);
    }
  }
  // The two blocks' directions, padded to 6-vectors, are orthonormal: removing each degenerate
  // one from the identity leaves the projector onto the rest.
  const auto drop_if_degenerate = [&](double localizability, int block,
                                      const Eigen::Vector3d& direction) {
    if (localizability >= config.min_localizability) return;
    Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
    v.segment<3>(block) = direction;
    out.projector -= v * v.transpose();
    ++out.degenerate_directions;
  };
  for (int k = 0; k < 3; ++k) {
    drop_if_degenerate(out.position(k), 0, out.position_directions.col(k));
    drop_if_degenerate(out.rotation(k), 3, out.rotation_directions.col(k));
  }
  return out;
}

}  // namespace lrodom::core
