#pragma once
// A sensor's mount in the body frame as lrodomd.yaml writes it:
//   extrinsic: {translation: [x, y, z], rotation_wxyz: [w, x, y, z]}
// p_body = rotation * p_sensor + translation; metres, a unit quaternion.

#include <Eigen/Geometry>
#include <optional>
#include <string_view>

namespace lrodom::daemon {

class YamlMap;

// Required when `fallback` is empty. Throws ConfigError for a translation that is not 3 finite
// numbers within 10 km, or a rotation that is not 4 numbers of norm 1 (within 1e-3).
Eigen::Isometry3d read_extrinsic(YamlMap& parent, std::string_view key,
                                 const std::optional<Eigen::Isometry3d>& fallback = std::nullopt);

}  // namespace lrodom::daemon
