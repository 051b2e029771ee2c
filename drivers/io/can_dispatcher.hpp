#pragma once
// One CAN bus's frames to its sensors: each frame goes to the decoder that claims its id (the
// radar's target list or the IMU's output groups), error frames to the error counters, and every
// other id is counted, not logged. Pure: no I/O, no threads, no allocation after construction.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "drivers/can/can_error.hpp"
#include "drivers/can/can_frame.hpp"
#include "drivers/io/socketcan_source.hpp"
#include "drivers/smartmicro/radar_cycle_assembler.hpp"
#include "drivers/xsens/imu_sample_assembler.hpp"

namespace lrodom::drivers::io {

struct CanBusConfig {
  std::uint8_t bus = 0;  // frames of other buses are not this dispatcher's
  std::optional<smartmicro::RadarCycleConfig> radar;
  std::optional<xsens::ImuSampleAssemblerConfig> imu;
};

enum class DispatchOutcome : std::uint8_t {
  kNothing,     // consumed, ignored or counted; nothing complete
  kRadarScan,   // radar_scan() holds a completed cycle
  kImuSample,   // imu_sample() holds a completed sample
};

// Ids no decoder claims, with how often each came: the first kTrackedIds distinct ones seen,
// the rest summed.
struct UnclaimedIds {
  static constexpr std::size_t kTrackedIds = 16;
  struct Entry {
    std::uint32_t id;
    bool extended;
    std::uint64_t frames;
  };
  std::array<Entry, kTrackedIds> entries{};
  std::size_t count = 0;              // entries in use
  std::uint64_t untracked_frames = 0;  // frames of ids beyond the first kTrackedIds
};

struct CanDispatchStats {
  std::uint64_t frames = 0;       // frames of this bus, error frames included
  std::uint64_t other_bus = 0;    // frames handed in from another bus
  std::uint64_t radar_frames = 0;
  std::uint64_t imu_frames = 0;
  std::uint64_t unclaimed_frames = 0;
  UnclaimedIds unclaimed;
  can::CanErrorCounters errors;
};

// The SocketCAN filters that pass exactly the ids this bus's decoders claim, so the kernel drops
// every other frame before it costs a socket buffer. (Error frames are selected separately, by
// their classes.)
std::vector<SocketCanFilter> kernel_filters(const CanBusConfig& config);

class CanDispatcher {
 public:
  // Throws std::invalid_argument when the radar's and the IMU's ids overlap or a decoder's own
  // configuration is bad (start-up only).
  explicit CanDispatcher(const CanBusConfig& config);

  DispatchOutcome dispatch(const can::CanFrame& frame) noexcept;

  // Valid after the matching outcome, until the decoder completes the next one.
  const core::RadarScan& radar_scan() const noexcept { return radar_->completed(); }
  const core::ImuSample& imu_sample() const noexcept { return imu_->completed(); }

  const CanDispatchStats& stats() const noexcept { return stats_; }
  // nullptr when the bus has no such sensor.
  const smartmicro::RadarCycleAssembler* radar() const noexcept { return radar_ ? &*radar_ : nullptr; }
  const xsens::ImuSampleAssembler* imu() const noexcept { return imu_ ? &*imu_ : nullptr; }
  std::uint8_t bus() const noexcept { return bus_; }

 private:
  void count_unclaimed(const can::CanFrame& frame) noexcept;

  std::uint8_t bus_;
  std::optional<smartmicro::RadarCycleAssembler> radar_;
  std::optional<xsens::ImuSampleAssembler> imu_;
  CanDispatchStats stats_;
};

}  // namespace lrodom::drivers::io
