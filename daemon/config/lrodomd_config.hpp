#pragma once
// lrodomd.yaml, whole: one loader for the daemon, the bench and the tests. Only `sensors:` is
// required, so the file lrodom-sim writes beside a run (its `sensors:` section alone) is a whole
// configuration. config/lrodomd.yaml documents every key with its default.

#include <string>

#include <yaml-cpp/yaml.h>

#include "core/pipeline/odometry_pipeline.hpp"
#include "daemon/config/dds_config.hpp"
#include "daemon/config/runtime_config.hpp"
#include "daemon/config/sensors_config.hpp"

namespace lrodom::daemon {

struct LrodomdConfig {
  SensorsConfig sensors;
  core::PipelineConfig odometry;
  RuntimeConfig runtime;
  LoggingConfig logging;
  DdsConfig dds;
  // The document with every default written in: what the daemon runs with, key by key.
  YAML::Node resolved;
};

// Throws ConfigError: the file, the key path, the bad value and what is allowed, or the YAML
// syntax error with its line; unknown keys at any level are errors.
LrodomdConfig load_config(const std::string& path);

// The same for a document in memory; `name` stands for the file in messages.
LrodomdConfig parse_config(const std::string& text, const std::string& name);

}  // namespace lrodom::daemon
