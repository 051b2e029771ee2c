#pragma once
// Loads of multi-byte fields from wire bytes, big-endian (network order, CAN signals of many
// sensors) and little-endian (Velodyne). Callers check bounds before loading; building values
// byte by byte keeps them free of alignment and aliasing concerns and of the host's byte order.

#include <cstddef>
#include <cstdint>
#include <span>

namespace lrodom::core {

inline std::uint16_t load_be16(std::span<const std::uint8_t> bytes, std::size_t at) noexcept {
  return static_cast<std::uint16_t>((bytes[at] << 8) | bytes[at + 1]);
}

inline std::uint32_t load_be32(std::span<const std::uint8_t> bytes, std::size_t at) noexcept {
  return (std::uint32_t{load_be16(bytes, at)} << 16) | load_be16(bytes, at + 2);
}

inline std::uint16_t load_le16(std::span<const std::uint8_t> bytes, std::size_t at) noexcept {
  return static_cast<std::uint16_t>(bytes[at] | (bytes[at + 1] << 8));
}

inline std::uint32_t load_le32(std::span<const std::uint8_t> bytes, std::size_t at) noexcept {
  return load_le16(bytes, at) | (std::uint32_t{load_le16(bytes, at + 2)} << 16);
}

}  // namespace lrodom::core
