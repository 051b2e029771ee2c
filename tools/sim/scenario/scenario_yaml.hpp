#pragma once
// Scenario files are read with the daemon's configuration reader: one reader and one set of
// error rules (key paths, allowed values, unknown keys) for every YAML file lrodom loads.

#include "daemon/config/yaml_map.hpp"

namespace lrodom::sim {

using daemon::above;
using daemon::at_least;
using daemon::between;
using daemon::format_number;
using daemon::parse_number;
using daemon::parse_unsigned;
using daemon::Range;
using daemon::read_numbers;
using daemon::yaml_text;
using daemon::YamlMap;

}  // namespace lrodom::sim
