#include "tools/sim/wire/smartmicro_encoder.hpp"

#include <numbers>

#include "tools/sim/wire/quantize.hpp"

namespace lrodom::sim {
namespace {

namespace can = drivers::can;

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The frame as a little-endian 64-bit word, built field by field.
struct Word {
  Word& put(unsigned lsb, unsigned bits, std::uint64_t field) noexcept {
    const std::uint64_t mask = (std::uint64_t{1} << bits) - 1;
    value = (value & ~(mask << lsb)) | ((field & mask) << lsb);
    return *this;
  }
  Word& put(unsigned lsb, unsigned bits, double physical, double step,
            std::int64_t offset) noexcept {
    return put(lsb, bits, quantize_unsigned(physical, step, offset, bits));
  }

  can::CanFrame frame(std::uint32_t id) const noexcept {
    can::CanFrame out;
    out.id = id;
    out.len = 8;
    for (std::size_t i = 0; i < 8; ++i) out.data[i] = static_cast<std::uint8_t>(value >> (8 * i));
    return out;
  }

  std::uint64_t value = 0;
};

}  // namespace

can::CanFrame encode_smartmicro_header(const SmartmicroHeader& header,
                                       std::uint32_t base_id) noexcept {
  return Word{}
      .put(0, 12, header.cycle_duration_s * 1e3, 0.064, 0)
      .put(15, 32, header.cycle_count)
      .put(47, 8, header.target_count)
      .put(56, 2, header.tx_antenna)
      .put(58, 2, header.frequency_sweep)
      .put(60, 2, header.center_frequency)
      .put(62, 2, std::uint64_t{0})
      .frame(base_id);
}

can::CanFrame encode_smartmicro_raw_header(std::uint8_t mux, std::uint64_t word,
                                           std::uint32_t base_id) noexcept {
  return Word{word}.put(62, 2, std::uint64_t{mux}).frame(base_id);
}

can::CanFrame encode_smartmicro_target_a(std::uint8_t index, const SmartmicroTarget& target,
                                         std::uint32_t base_id) noexcept {
  return Word{}
      .put(0, 1, std::uint64_t{0})
      .put(1, 13, target.range_m, 0.04, 0)
      .put(22, 10, target.azimuth_rad * kDegPerRad, 0.16, 511)
      .put(39, 12, target.radial_speed_mps, 0.04, 2992)
      .frame(base_id + 1 + index);
}

can::CanFrame encode_smartmicro_target_b(std::uint8_t index, const SmartmicroTarget& target,
                                         std::uint32_t base_id) noexcept {
  return Word{}
      .put(0, 1, std::uint64_t{1})
      .put(1, 8, target.rcs_dbsm, 0.2, 75)
      .put(9, 8, target.power_db, 1.0, 0)
      .put(17, 8, target.noise_db, 0.5, 0)
      .put(37, 10, target.elevation_rad * kDegPerRad, 0.04, 511)
      .frame(base_id + 1 + index);
}

}  // namespace lrodom::sim
