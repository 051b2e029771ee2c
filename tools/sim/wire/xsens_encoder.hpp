#pragma once
// Data frames of an Xsens MTi's CAN output, from physical values, as the sensor sends them: every
// field big-endian, vectors as signed 16-bit fixed point (Xsens' CAN interface documentation):
//
//   id 0x005 sample time fine, u32, 100 us ticks      id 0x006 group counter, u16
//   id 0x011 status word, u32                         id 0x021 quaternion q0..q3, 4 x int16 / 2^15
//   id 0x032 rate of turn x, y, z, 3 x int16 / 2^9 rad/s
//   id 0x034 acceleration x, y, z, 3 x int16 / 2^8 m/s^2
//
// Vector components are rounded to the field's step and saturated to int16. The ids are the
// defaults; each sensor can be configured otherwise, hence the parameter. Frames have time_ns 0:
// the caller times them (CanBusClock).

#include <array>
#include <cstdint>

#include "drivers/can/can_frame.hpp"

namespace lrodom::sim {

inline constexpr std::uint32_t kXsensSampleTimeId = 0x005;
inline constexpr std::uint32_t kXsensGroupCounterId = 0x006;
inline constexpr std::uint32_t kXsensStatusWordId = 0x011;
inline constexpr std::uint32_t kXsensQuaternionId = 0x021;
inline constexpr std::uint32_t kXsensRateOfTurnId = 0x032;
inline constexpr std::uint32_t kXsensAccelerationId = 0x034;

drivers::can::CanFrame encode_xsens_sample_time(std::uint32_t ticks,
                                                std::uint32_t id = kXsensSampleTimeId) noexcept;
drivers::can::CanFrame encode_xsens_group_counter(std::uint16_t counter,
                                                  std::uint32_t id = kXsensGroupCounterId) noexcept;
drivers::can::CanFrame encode_xsens_status_word(std::uint32_t status,
                                                std::uint32_t id = kXsensStatusWordId) noexcept;
// w, x, y, z.
drivers::can::CanFrame encode_xsens_quaternion(const std::array<double, 4>& q,
                                               std::uint32_t id = kXsensQuaternionId) noexcept;
drivers::can::CanFrame encode_xsens_rate_of_turn(const std::array<double, 3>& radps,
                                                 std::uint32_t id = kXsensRateOfTurnId) noexcept;
// Specific force (+9.81 on z at rest, z up).
drivers::can::CanFrame encode_xsens_acceleration(const std::array<double, 3>& mps2,
                                                 std::uint32_t id = kXsensAccelerationId) noexcept;

}  // namespace lrodom::sim
