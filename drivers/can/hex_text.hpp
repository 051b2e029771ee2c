#pragma once
// "0x1F", "0x400": how configuration errors and reports write CAN ids, masks and class bits.

#include <cstdint>
#include <cstdio>
#include <string>

namespace lrodom::drivers::can {

inline std::string hex_text(std::uint32_t value, int min_digits = 1) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%0*X", min_digits, value);
  return text;
}

}  // namespace lrodom::drivers::can
