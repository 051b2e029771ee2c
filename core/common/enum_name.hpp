#pragma once
// The configuration names of an enum's values, kept next to the enum so that the loader, the
// tools and the messages spell them one way.

#include <optional>
#include <span>
#include <string_view>

namespace lrodom::core {

template <typename E>
struct EnumName {
  std::string_view name;
  E value;
};

template <typename E>
constexpr std::optional<E> enum_from_name(std::span<const EnumName<E>> names,
                                          std::string_view name) {
  for (const EnumName<E>& n : names) {
    if (n.name == name) return n.value;
  }
  return std::nullopt;
}

template <typename E>
constexpr std::string_view name_of(std::span<const EnumName<E>> names, E value) {
  for (const EnumName<E>& n : names) {
    if (n.value == value) return n.name;
  }
  return "unknown";
}

}  // namespace lrodom::core
