#pragma once

#include <stdexcept>

namespace lrodom::daemon {

// A configuration that cannot be loaded: the message names the file, the key path, the bad value
// and what is allowed (`sensors.lidar.data_port: 0 is not allowed (an integer 1..65535, ...)`).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lrodom::daemon
