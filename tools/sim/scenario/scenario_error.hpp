#pragma once

#include <stdexcept>

namespace lrodom::sim {

// A scenario file that cannot be loaded: the message names the file, the key path, the bad value
// and what is allowed.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lrodom::sim
