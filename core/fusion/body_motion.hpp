#pragma once
// The body's rigid motion between two instants, for moving radar points measured at the radar's
// time into the body frame at the LiDAR scan's reference time.
//
// Over the tens of milliseconds between a radar cycle and a LiDAR scan's end, the rotation
// comes from the gyro and the translation from a body velocity held constant in the body frame
// (the radar's ego-velocity of that cycle, moved to the body origin): with a constant yaw rate
// this is an exact circular arc. Accelerometers are not integrated: over such an interval the
// velocity measurement is better than double integration.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

#include "core/common/imu_sample.hpp"
#include "core/common/time.hpp"

namespace lrodom::core {

// T such that p_to = T * p_from, for a point fixed in the world, p_from in the body frame at
// time `from` and p_to in the body frame at time `to`. Works for either order of the two times
// (from > to gives the inverse motion) and returns the identity when they are equal.
//
// imu: samples in time order (any span covering the interval; others are ignored). The angular
// rate is linear between samples and held constant before the first and after the last; each
// piece is integrated with its mid-point rate, the translation as the exact arc of that rate
// (so a constant rate gives the exact arc, whatever the sample spacing). With no samples the
// rotation is the identity (the caller has no gyro: the motion is a straight line) and only the
// translation remains. body_velocity: the body's velocity in the body frame, constant over the
// interval.
Eigen::Isometry3d body_motion_between(std::span<const ImuSample> imu, TimeNs from, TimeNs to,
                                      const Eigen::Vector3d& body_velocity) noexcept;

// The body's velocity in the body frame from the radar's own velocity (radar frame), the radar's
// extrinsic and the body's angular rate: v_radar = R_rb (v_body + w x t_br), so
// v_body = R_br v_radar - w x t_br.
Eigen::Vector3d body_velocity_from_radar(const Eigen::Vector3d& radar_velocity,
                                         const Eigen::Isometry3d& body_from_radar,
                                         const Eigen::Vector3d& body_angular_rate) noexcept;

// The gyro rate at time t (linear between samples, held at the ends); zero with no samples.
Eigen::Vector3d angular_rate_at(std::span<const ImuSample> imu, TimeNs t) noexcept;

}  // namespace lrodom::core
