#include "tools/sim/runner/imu_frames.hpp"

#include "tools/sim/wire/xsens_encoder.hpp"

namespace lrodom::sim {

std::array<drivers::can::CanFrame, kImuGroupFrames> encode_imu_group(
    const ImuMeasurement& sample, core::TimeNs sensor_time_ns, std::uint16_t group_counter,
    const ImuSetup& setup) noexcept {
  const auto ticks = static_cast<std::uint32_t>(
      static_cast<std::uint64_t>(sensor_time_ns / kImuSampleTimeTickNs) & 0xFFFF'FFFFu);
  const Eigen::Quaterniond& q = sample.truth.orientation;
  return {
      encode_xsens_sample_time(ticks, setup.sample_time_id),
      encode_xsens_group_counter(group_counter, setup.group_counter_id),
      encode_xsens_status_word(kImuStatusHealthy, setup.status_word_id),
      encode_xsens_quaternion({q.w(), q.x(), q.y(), q.z()}, setup.quaternion_id),
      encode_xsens_rate_of_turn({sample.gyro.x(), sample.gyro.y(), sample.gyro.z()},
                                setup.rate_of_turn_id),
      encode_xsens_acceleration({sample.accel.x(), sample.accel.y(), sample.accel.z()},
                                setup.acceleration_id),
  };
}

}  // namespace lrodom::sim
