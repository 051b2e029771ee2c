#pragma once
// One IMU measurement: angular rate and specific force in the IMU (body) frame.

#include <array>
#include <cstdint>

#include "core/common/time.hpp"

namespace lrodom::core {

struct ImuSample {
  TimeNs time_ns = 0;                  // on the host base (mapped from the sensor clock)
  std::uint32_t sensor_time = 0;       // the sensor's own sample time, raw ticks
  std::uint16_t sequence = 0;          // the sensor's packet/group counter
  std::array<double, 3> gyro_radps{};  // angular rate, rad/s
  std::array<double, 3> accel_mps2{};  // specific force, m/s^2
  bool has_orientation = false;
  std::array<double, 4> orientation_wxyz{1.0, 0.0, 0.0, 0.0};  // sensor's own estimate
  std::uint32_t status = 0;                                    // the sensor's status word
};

}  // namespace lrodom::core
