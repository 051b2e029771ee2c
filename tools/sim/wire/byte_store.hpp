#pragma once
// Stores of multi-byte fields into wire bytes, the counterpart of core/common/byte_order.hpp's
// loads. Byte by byte, so the output does not depend on the host's byte order. Callers size the
// buffer.

#include <cstddef>
#include <cstdint>
#include <span>

namespace lrodom::sim {

inline void store_be16(std::span<std::uint8_t> out, std::size_t at, std::uint16_t v) noexcept {
  out[at] = static_cast<std::uint8_t>(v >> 8);
  out[at + 1] = static_cast<std::uint8_t>(v);
}

inline void store_be32(std::span<std::uint8_t> out, std::size_t at, std::uint32_t v) noexcept {
  store_be16(out, at, static_cast<std::uint16_t>(v >> 16));
  store_be16(out, at + 2, static_cast<std::uint16_t>(v));
}

inline void store_le16(std::span<std::uint8_t> out, std::size_t at, std::uint16_t v) noexcept {
  out[at] = static_cast<std::uint8_t>(v);
  out[at + 1] = static_cast<std::uint8_t>(v >> 8);
}

inline void store_le32(std::span<std::uint8_t> out, std::size_t at, std::uint32_t v) noexcept {
  store_le16(out, at, static_cast<std::uint16_t>(v));
  store_le16(out, at + 2, static_cast<std::uint16_t>(v >> 16));
}

}  // namespace lrodom::sim
