#pragma once
// The `odometry:` section of lrodomd.yaml: the pipeline's method and every tunable of the
// ego-velocity estimator, the input selector and the LiDAR-inertial filter, each key named as
// its field in core (angles in degrees, `_deg`, where core holds radians) and defaulting to
// core's documented default. config/lrodomd.yaml lists them all.

#include "core/pipeline/odometry_pipeline.hpp"

namespace lrodom::daemon {

class YamlMap;

// Reads `odometry` (the section's map, empty for the defaults) and checks every value against
// what core accepts; throws ConfigError naming the key path, the value and what is allowed.
core::PipelineConfig read_odometry(YamlMap& odometry);

}  // namespace lrodom::daemon
