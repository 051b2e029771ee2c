// The filter's models against independent truth: the error-state transition and the radar
// velocity Jacobian against numerical differentiation of the nominal models, the propagation
// against closed-form motions, the manifold operations, and the plane fit on hand-built points.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "core/lio/imu_propagation.hpp"
#include "core/lio/lio_state.hpp"
#include "core/lio/plane_fit.hpp"
#include "core/lio/radar_velocity_model.hpp"

namespace {

using namespace lrodom::core;

NavState some_state() {
  NavState x;
  x.position = {3.0, -2.0, 0.5};
  x.rotation = so3_exp(Eigen::Vector3d{0.1, -0.2, 1.3});
  x.velocity = {1.2, 0.4, -0.1};
  x.gyro_bias = {0.01, -0.02, 0.005};
  x.accel_bias = {0.05, 0.02, -0.03};
  x.gravity = {0.1, -0.05, -9.8};
  return x;
}

TEST(LioState, BoxplusAndBoxminusAreInverse) {
  const NavState x = some_state();
  ErrorVector d;
  for (int i = 0; i < kErrorDim; ++i) d(i) = 0.01 * (i + 1) * (i % 2 ? -1.0 : 1.0);
  const ErrorVector back = boxminus(boxplus(x, d), x);
  EXPECT_LT((back - d).norm(), 1e-12);
  // Rotation errors are on the right: R Exp(dtheta).
  const Eigen::Vector3d dtheta = d.segment<3>(kErrRotation);
  EXPECT_LT((boxplus(x, d).rotation - x.rotation * so3_exp(dtheta)).norm(), 1e-14);
}

TEST(LioState, ExpAndLogOfSo3) {
  const Eigen::Vector3d w{0.3, -1.1, 2.0};
  EXPECT_LT((so3_log(so3_exp(w)) - w).norm(), 1e-12);
  // A quarter turn about z takes x to y.
  const Eigen::Vector3d y = so3_exp(Eigen::Vector3d{0.0, 0.0, M_PI / 2}) * Eigen::Vector3d::UnitX();
  EXPECT_LT((y - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((so3_exp(Eigen::Vector3d{1e-12, 0.0, 0.0}) - Eigen::Matrix3d::Identity()).norm(),
            1e-11);
}

TEST(ImuPropagation, TransitionMatchesNumericalDifferentiation) {
  const NavState x = some_state();
  const Eigen::Vector3d gyro{0.2, -0.1, 0.5};
  const Eigen::Vector3d accel{0.5, 0.3, 9.7};
  const double dt = 0.005;
  ImuNoise quiet;
  quiet.gyro_noise = quiet.accel_noise = quiet.gyro_bias_walk = quiet.accel_bias_walk = 0.0;
  // The numerical transition: central differences of the nominal step under each error
  // direction. propagate_imu gives F only through P' = F P F^T; with P = I that is F F^T, which
  // still shows every block of F with its sign in the cross terms.
  ErrorCovariance numeric;
  const auto step = [&](NavState s) {
    ErrorCovariance unused = ErrorCovariance::Zero();
    propagate_imu(s, unused, gyro, accel, dt, quiet);
    return s;
  };
  const NavState base = step(x);
  const double eps = 1e-6;
  for (int i = 0; i < kErrorDim; ++i) {
    ErrorVector d = ErrorVector::Zero();
    d(i) = eps;
    const NavState plus = step(boxplus(x, d));
    d(i) = -eps;
    const NavState minus = step(boxplus(x, d));
    numeric.col(i) = (boxminus(plus, base) - boxminus(minus, base)) / (2.0 * eps);
  }
  ErrorCovariance p = ErrorCovariance::Identity();
  NavState y = x;
  propagate_imu(y, p, gyro, accel, dt, quiet);
  // The same product to first order in dt: the analytical F rotates the specific force at the
  // step's middle and takes the gyro bias's effect to first order, about 5e-5 here, while the
  // velocity-rotation block itself is 0.05.
  const ErrorCovariance expected = numeric * numeric.transpose();
  EXPECT_LT((p - expected).cwiseAbs().maxCoeff(), 2e-4) << (p - expected);
}

TEST(ImuPropagation, ClosedFormMotions) {
  ImuNoise noise;
  ErrorCovariance p = ErrorCovariance::Identity() * 1e-6;
  // At rest, level: the specific force balances gravity and nothing moves.
  NavState rest;
  for (int k = 0; k < 200; ++k) {
    propagate_imu(rest, p, Eigen::Vector3d::Zero(), Eigen::Vector3d{0.0, 0.0, 9.81}, 0.005, noise);
  }
  EXPECT_LT(rest.position.norm(), 1e-12);
  EXPECT_LT(rest.velocity.norm(), 1e-12);
  // Turning at 0.5 rad/s about z for 2 s: yaw 1 rad.
  NavState turn;
  for (int k = 0; k < 400; ++k) {
    propagate_imu(turn, p, Eigen::Vector3d{0.0, 0.0, 0.5}, Eigen::Vector3d{0.0, 0.0, 9.81}, 0.005,
                  noise);
  }
  EXPECT_NEAR(so3_log(turn.rotation).z(), 1.0, 1e-9);
  // 2 m/s^2 forward for 1 s from rest: 1 m and 2 m/s.
  NavState push;
  for (int k = 0; k < 200; ++k) {
    propagate_imu(push, p, Eigen::Vector3d::Zero(), Eigen::Vector3d{2.0, 0.0, 9.81}, 0.005, noise);
  }
  EXPECT_NEAR(push.position.x(), 1.0, 1e-9);
  EXPECT_NEAR(push.velocity.x(), 2.0, 1e-9);
  // A circle: constant yaw rate w and a centripetal force v w to the left: speed and radius hold.
  NavState circle;
  circle.velocity = {2.0, 0.0, 0.0};
  const double w = 0.4;
  const int steps = static_cast<int>(std::round(2.0 * M_PI / w / 0.001));
  for (int k = 0; k < steps; ++k) {
    propagate_imu(circle, p, Eigen::Vector3d{0.0, 0.0, w}, Eigen::Vector3d{0.0, 2.0 * w, 9.81},
                  0.001, noise);
  }
  // Back where it started after one full turn (radius 5 m), to the integrator's accuracy.
  EXPECT_LT(circle.position.norm(), 2e-3);
  EXPECT_NEAR(circle.velocity.norm(), 2.0, 1e-6);
  // The covariance stays symmetric and grows.
  EXPECT_LT((p - p.transpose()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(p(kErrPosition, kErrPosition), 1e-6);
}

TEST(RadarVelocityModel, JacobianMatchesNumericalDifferentiation) {
  const NavState x = some_state();
  const Eigen::Vector3d gyro{0.1, 0.3, -0.6};
  const Eigen::Matrix3d r_br = so3_exp(Eigen::Vector3d{0.0, -0.035, 0.1});
  const Eigen::Vector3d l_br{0.9, 0.1, 0.2};
  const RadarVelocityPrediction p = predict_radar_velocity(x, gyro, r_br, l_br);
  // Hand-computed: the lever arm adds (w - b_g) x l_br.
  const Eigen::Vector3d expect =
      r_br.transpose() * (x.rotation.transpose() * x.velocity + (gyro - x.gyro_bias).cross(l_br));
  EXPECT_LT((p.velocity - expect).norm(), 1e-14);
  const double eps = 1e-6;
  for (int i = 0; i < kErrorDim; ++i) {
    ErrorVector d = ErrorVector::Zero();
    d(i) = eps;
    const Eigen::Vector3d plus = predict_radar_velocity(boxplus(x, d), gyro, r_br, l_br).velocity;
    d(i) = -eps;
    const Eigen::Vector3d minus = predict_radar_velocity(boxplus(x, d), gyro, r_br, l_br).velocity;
    EXPECT_LT(((plus - minus) / (2.0 * eps) - p.jacobian.col(i)).norm(), 1e-8) << "column " << i;
  }
}

TEST(RadarVelocityModel, AMeasurementOfThePastHasTheJacobianOfNumericalDifferentiation) {
  const NavState x = some_state();
  const Eigen::Vector3d gyro{0.1, 0.3, -0.6};
  const Eigen::Matrix3d r_br = so3_exp(Eigen::Vector3d{0.0, -0.035, 0.1});
  const Eigen::Vector3d l_br{0.9, 0.1, 0.2};
  ImuMotionSince since;
  since.rotation = so3_exp(Eigen::Vector3d{0.01, -0.004, 0.03});
  since.velocity = {0.05, -0.02, 0.39};
  since.dt = 0.04;
  const RadarVelocityPrediction p = predict_radar_velocity(x, gyro, r_br, l_br, since);
  const double eps = 1e-6;
  for (int i = 0; i < kErrorDim; ++i) {
    ErrorVector d = ErrorVector::Zero();
    d(i) = eps;
    const Eigen::Vector3d plus =
        predict_radar_velocity(boxplus(x, d), gyro, r_br, l_br, since).velocity;
    d(i) = -eps;
    const Eigen::Vector3d minus =
        predict_radar_velocity(boxplus(x, d), gyro, r_br, l_br, since).velocity;
    EXPECT_LT(((plus - minus) / (2.0 * eps) - p.jacobian.col(i)).norm(), 1e-8) << "column " << i;
  }
}

TEST(RadarVelocityModel, AMeasurementOfThePastIsTheBodyVelocityThen) {
  // Hand-worked motions over the 40 ms from a cycle's time t to the state's, level, gravity
  // -9.81 along z, the radar at the body's origin and axes.
  const double dt = 0.04;
  const Eigen::Vector3d up_force{0.0, 0.0, 9.81};  // the specific force of holding still
  NavState x;
  // 1. Accelerating at 2 m/s^2 straight ahead: 10 m/s now, 9.92 m/s at t.
  x.velocity = {10.0, 0.0, 0.0};
  ImuMotionSince ahead;
  ahead.velocity = (Eigen::Vector3d{2.0, 0.0, 0.0} + up_force) * dt;
  ahead.dt = dt;
  const Eigen::Vector3d then =
      predict_radar_velocity(x, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(),
                             Eigen::Vector3d::Zero(), ahead)
          .velocity;
  EXPECT_LT((then - Eigen::Vector3d{9.92, 0.0, 0.0}).norm(), 1e-12);
  // 2. Sliding at 10 m/s along the world's x while yawing at 0.5 rad/s: the body's velocity
  // turns by -0.02 rad against the body over the interval, so at t it is that of 0.02 rad less
  // yaw.
  const double yaw = 0.7, rate = 0.5;
  x.rotation = so3_exp(Eigen::Vector3d{0.0, 0.0, yaw});
  ImuMotionSince turning;
  turning.rotation = so3_exp(Eigen::Vector3d{0.0, 0.0, rate * dt});
  turning.velocity = up_force * dt;  // the yaw turns the vertical force into itself
  turning.dt = dt;
  const Eigen::Vector3d turned =
      predict_radar_velocity(x, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(),
                             Eigen::Vector3d::Zero(), turning)
          .velocity;
  const Eigen::Vector3d truth =
      so3_exp(Eigen::Vector3d{0.0, 0.0, yaw - rate * dt}).transpose() * x.velocity;
  EXPECT_LT((turned - truth).norm(), 1e-12);
  EXPECT_GT((turned - x.rotation.transpose() * x.velocity).norm(), 0.19);  // 10 m/s x 0.02 rad
}

TEST(PlaneFit, FitsAPlaneAndRejectsOutliersAndLines) {
  // The plane x + 2y + 2z = 9: in the fit's form n . x + d = 0 with d = 1 / |m| > 0, the unit
  // normal -(1, 2, 2) / 3 and offset 3 (the normal points from the plane towards the origin).
  std::vector<Eigen::Vector3f> pts;
  for (const auto& yz :
       {std::array{0.0f, 0.0f}, {1.0f, 0.5f}, {-1.0f, 2.0f}, {0.5f, -1.0f}, {2.0f, 1.0f}}) {
    pts.emplace_back(9.0f - 2.0f * yz[0] - 2.0f * yz[1], yz[0], yz[1]);
  }
  Plane plane;
  ASSERT_TRUE(fit_plane(pts, 0.1, plane));
  EXPECT_LT((plane.normal + Eigen::Vector3d{1.0, 2.0, 2.0} / 3.0).norm(), 1e-6);
  EXPECT_NEAR(plane.offset, 3.0, 1e-5);
  EXPECT_NEAR(plane.distance({3.0, 3.0, 0.0}), 0.0, 1e-5);   // on it
  EXPECT_NEAR(plane.distance({4.0, 5.0, 5.0}), -5.0, 1e-5);  // (24 - 9) / 3 beyond it
  // One neighbour 1 m off the plane: the least-squares plane tilts towards it, but not enough
  // to bring every neighbour within 0.1 m.
  pts[0] += Eigen::Vector3f{1.0f, 2.0f, 2.0f} / 3.0f;
  EXPECT_FALSE(fit_plane(pts, 0.1, plane));
  // Collinear points have no plane; fewer than 3 neither.
  const std::vector<Eigen::Vector3f> line{{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}, {5, 5, 5}};
  EXPECT_FALSE(fit_plane(line, 0.1, plane));
  EXPECT_FALSE(fit_plane(std::span(pts).first(2), 0.1, plane));
}

}  // namespace
