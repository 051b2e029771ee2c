#pragma once
// A whole lrodomd.yaml as lrodom-sim writes it (the `sensors:` section of a simulated run),
// for the loader's tests to edit line by line.

#include <string>

#include "daemon/config/config_error.hpp"
#include "daemon/config/lrodomd_config.hpp"

namespace lrodom::daemon::test {

inline const std::string kSimulatorSensors = R"(# lrodomd sensors for a simulated run
sensors:
  lidar:
    model: vlp16
    return_mode: strongest
    source_address: 192.168.1.201
    data_port: 2368
    position_port: 8308
    rpm: 600.0
    cut_azimuth_deg: 0
    extrinsic:
      translation: [0.100000, 0.000000, 0.300000]
      rotation_wxyz: [1.000000000, 0.000000000, 0.000000000, 0.000000000]
  can:
    - interface: can0
      bit_rate: 1000000
  radar:
    type: smartmicro
    interface: can0
    layout: v5
    base_id: 0x400
    cycle_rate_hz: 20.000
    latency_ms: 5.100
    extrinsic:
      translation: [0.900000, 0.000000, 0.100000]
      rotation_wxyz: [0.991444861, 0.000000000, 0.130526192, 0.000000000]
  imu:
    type: xsens-mti
    interface: can0
    rate_hz: 200.0
    sends_sample_time: true
    ids: {sample_time: 0x005, group_counter: 0x006, status_word: 0x011, quaternion: 0x021, rate_of_turn: 0x032, acceleration: 0x034}
    latency_ms: 2.000
    extrinsic:
      translation: [0.000000, 0.000000, 0.000000]
      rotation_wxyz: [1.000000000, 0.000000000, 0.000000000, 0.000000000]
)";

// The text with the first `from` replaced by `to`; `from` must be there.
inline std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "' in the text");
  return text.replace(at, from.size(), to);
}

// The loader's message for a text, or "accepted".
inline std::string error_of(const std::string& text) {
  try {
    parse_config(text, "test.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace lrodom::daemon::test
