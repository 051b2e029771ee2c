#pragma once
// Whether a message or a program's output contains a part: the tests of errors and logs ask it.

#include <string>

namespace lrodom::test {

inline bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace lrodom::test
