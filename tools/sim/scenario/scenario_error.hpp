#pragma once

#include "daemon/config/config_error.hpp"

namespace lrodom::sim {

// A scenario file that cannot be loaded: the message names the file, the key path, the bad value
// and what is allowed. The configuration reader's error, as scenarios are read with it.
using ScenarioError = daemon::ConfigError;

}  // namespace lrodom::sim
