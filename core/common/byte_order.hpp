#pragma once
// Network byte order loads for the frame decoder. Callers check bounds before loading; building
// values byte by byte keeps them free of alignment and aliasing concerns.

#include <cstddef>
#include <cstdint>
#include <span>

namespace lrodom::drivers::capture {

inline std::uint16_t load_be16(std::span<const std::uint8_t> bytes, std::size_t at) noexcept {
  return static_cast<std::uint16_t>((bytes[at] << 8) | bytes[at + 1]);
}

}  // namespace lrodom::drivers::capture
