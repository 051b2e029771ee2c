#include "drivers/xsens/mti_can_fields.hpp"

#include "core/common/byte_order.hpp"

namespace lrodom::drivers::xsens {
namespace {

using core::load_be16;
using core::load_be32;

// Two's complement reinterpretation; well defined since C++20.
double scaled_be16(std::span<const std::uint8_t> b, std::size_t at, double lsb) noexcept {
  return static_cast<std::int16_t>(load_be16(b, at)) * lsb;
}

template <std::size_t N>
std::optional<std::array<double, N>> decode_vector(std::span<const std::uint8_t> payload,
                                                   double lsb) noexcept {
  if (payload.size() != 2 * N) return std::nullopt;
  std::array<double, N> v{};
  for (std::size_t i = 0; i < N; ++i) v[i] = scaled_be16(payload, 2 * i, lsb);
  return v;
}

}  // namespace

std::optional<std::uint8_t> decode_error(std::span<const std::uint8_t> payload) noexcept {
  if (payload.size() != kErrorDlc) return std::nullopt;
  return payload[0];
}

std::optional<std::uint32_t> decode_sample_time(std::span<const std::uint8_t> payload) noexcept {
  if (payload.size() != kSampleTimeDlc) return std::nullopt;
  return load_be32(payload, 0);
}

std::optional<std::uint16_t> decode_group_counter(std::span<const std::uint8_t> payload) noexcept {
  if (payload.size() != kGroupCounterDlc) return std::nullopt;
  return load_be16(payload, 0);
}

std::optional<std::uint32_t> decode_status_word(std::span<const std::uint8_t> payload) noexcept {
  if (payload.size() != kStatusWordDlc) return std::nullopt;
  return load_be32(payload, 0);
}

std::optional<std::array<double, 4>> decode_quaternion(
    std::span<const std::uint8_t> payload) noexcept {
  static_assert(kQuaternionDlc == 2 * 4);
  return decode_vector<4>(payload, kQuaternionLsb);
}

std::optional<std::array<double, 3>> decode_rate_of_turn(
    std::span<const std::uint8_t> payload) noexcept {
  static_assert(kRateOfTurnDlc == 2 * 3);
  return decode_vector<3>(payload, kRateOfTurnLsbRadps);
}

std::optional<std::array<double, 3>> decode_acceleration(
    std::span<const std::uint8_t> payload) noexcept {
  static_assert(kAccelerationDlc == 2 * 3);
  return decode_vector<3>(payload, kAccelerationLsbMps2);
}

}  // namespace lrodom::drivers::xsens
