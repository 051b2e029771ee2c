#pragma once
// Xsens MTi CAN output: the payload of each data frame, decoded without interpretation. Pure
// functions over bytes. Every field is big-endian; vectors are signed 16-bit fixed point with
// the scale of Xsens' CAN interface documentation. A payload of any other length than its
// field's is refused (nullopt): the MTi always sends the full field.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "core/common/time.hpp"

namespace lrodom::drivers::xsens {

// Data lengths of the frames, in bytes.
inline constexpr std::size_t kErrorDlc = 1;
inline constexpr std::size_t kSampleTimeDlc = 4;
inline constexpr std::size_t kGroupCounterDlc = 2;
inline constexpr std::size_t kStatusWordDlc = 4;
inline constexpr std::size_t kQuaternionDlc = 8;
inline constexpr std::size_t kRateOfTurnDlc = 6;
inline constexpr std::size_t kAccelerationDlc = 6;

// SampleTimeFine counts at 10 kHz on the sensor's own oscillator and wraps at 2^32 (~5 days).
inline constexpr core::TimeNs kSampleTimeTickNs = 100 * core::kNsPerUs;
inline constexpr int kSampleTimeBits = 32;

// Value of one least significant bit.
inline constexpr double kRateOfTurnLsbRadps = 1.0 / 512.0;   // full scale +-64 rad/s
inline constexpr double kAccelerationLsbMps2 = 1.0 / 256.0;  // full scale +-128 m/s^2
inline constexpr double kQuaternionLsb = 1.0 / 32768.0;      // -1 .. 1 - 2^-15

std::optional<std::uint8_t> decode_error(std::span<const std::uint8_t> payload) noexcept;
std::optional<std::uint32_t> decode_sample_time(std::span<const std::uint8_t> payload) noexcept;
std::optional<std::uint16_t> decode_group_counter(std::span<const std::uint8_t> payload) noexcept;
std::optional<std::uint32_t> decode_status_word(std::span<const std::uint8_t> payload) noexcept;
// q0 (w), q1, q2, q3: the sensor's orientation estimate.
std::optional<std::array<double, 4>> decode_quaternion(
    std::span<const std::uint8_t> payload) noexcept;
// x, y, z in rad/s.
std::optional<std::array<double, 3>> decode_rate_of_turn(
    std::span<const std::uint8_t> payload) noexcept;
// x, y, z in m/s^2 (specific force: +9.81 on z at rest, z up).
std::optional<std::array<double, 3>> decode_acceleration(
    std::span<const std::uint8_t> payload) noexcept;

}  // namespace lrodom::drivers::xsens
