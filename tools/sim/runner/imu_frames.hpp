#pragma once
// One IMU sample as the MTi puts it on the bus: an output group of six classic frames in its
// default output order (sample time, group counter, status word, quaternion, rate of turn,
// acceleration), each field quantised to the CAN scaling by the Xsens encoder.

#include <array>
#include <cstdint>

#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"
#include "tools/sim/motion/imu_model.hpp"
#include "tools/sim/scenario/scenario.hpp"

namespace lrodom::sim {

inline constexpr std::size_t kImuGroupFrames = 6;
// The MTi's sample time counts 100 us ticks of its own clock.
inline constexpr core::TimeNs kImuSampleTimeTickNs = 100'000;
// Status word bits 0 (self test passed) and 1 (orientation filter valid): a healthy, settled unit.
inline constexpr std::uint32_t kImuStatusHealthy = 0x3;

// `sensor_time_ns`: the sample's instant on the IMU's own clock; its sample-time field is that
// in 100 us ticks, modulo 2^32 as the 32-bit field wraps. The orientation sent is the true one
// (the MTi's own filter output stands in for it; lrodom does not use it for odometry).
std::array<drivers::can::CanFrame, kImuGroupFrames> encode_imu_group(
    const ImuMeasurement& sample, core::TimeNs sensor_time_ns, std::uint16_t group_counter,
    const ImuSetup& setup) noexcept;

}  // namespace lrodom::sim
