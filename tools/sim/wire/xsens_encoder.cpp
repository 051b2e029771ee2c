#include "tools/sim/wire/xsens_encoder.hpp"

#include <cstddef>

#include "tools/sim/wire/byte_store.hpp"
#include "tools/sim/wire/quantize.hpp"

namespace lrodom::sim {
namespace {

namespace can = drivers::can;

constexpr double kQuaternionStep = 1.0 / 32768.0;
constexpr double kRateOfTurnStep = 1.0 / 512.0;
constexpr double kAccelerationStep = 1.0 / 256.0;

can::CanFrame frame_of(std::uint32_t id, std::uint8_t len) noexcept {
  can::CanFrame out;
  out.id = id;
  out.len = len;
  return out;
}

template <std::size_t N>
can::CanFrame int16_vector(std::uint32_t id, const std::array<double, N>& values,
                           double step) noexcept {
  can::CanFrame out = frame_of(id, static_cast<std::uint8_t>(2 * N));
  for (std::size_t i = 0; i < N; ++i) {
    store_be16(out.data, 2 * i, static_cast<std::uint16_t>(quantize_int16(values[i], step)));
  }
  return out;
}

}  // namespace

can::CanFrame encode_xsens_sample_time(std::uint32_t ticks, std::uint32_t id) noexcept {
  can::CanFrame out = frame_of(id, 4);
  store_be32(out.data, 0, ticks);
  return out;
}

can::CanFrame encode_xsens_group_counter(std::uint16_t counter, std::uint32_t id) noexcept {
  can::CanFrame out = frame_of(id, 2);
  store_be16(out.data, 0, counter);
  return out;
}

can::CanFrame encode_xsens_status_word(std::uint32_t status, std::uint32_t id) noexcept {
  can::CanFrame out = frame_of(id, 4);
  store_be32(out.data, 0, status);
  return out;
}

can::CanFrame encode_xsens_quaternion(const std::array<double, 4>& q, std::uint32_t id) noexcept {
  return int16_vector(id, q, kQuaternionStep);
}

can::CanFrame encode_xsens_rate_of_turn(const std::array<double, 3>& radps,
                                        std::uint32_t id) noexcept {
  return int16_vector(id, radps, kRateOfTurnStep);
}

can::CanFrame encode_xsens_acceleration(const std::array<double, 3>& mps2,
                                        std::uint32_t id) noexcept {
  return int16_vector(id, mps2, kAccelerationStep);
}

}  // namespace lrodom::sim
