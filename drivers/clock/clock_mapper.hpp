#pragma once
// Maps a sensor's free-running sample counter onto the host time base, using only the receive
// times of the frames that carry it. docs/clock_mapping.md explains the method and its tests.
//
// Model: receive = sensor_time * (1 + skew) + offset + delay, with delay >= 0. Bus arbitration,
// interrupt latency and scheduling only ever make a frame late, never early, so the lower
// envelope of (receive - sensor_time) over time is the delay-free offset line. The mapper keeps
// the minimum of that difference per sub-window of sensor time (a min filter: delayed frames
// never set it), fits a line through the recent minima (least squares, then again without the
// minima that sit above it by more than fit_tolerance_ns: sub-windows in which every frame was
// late) and maps each sample time through the line. The line changes once per sub-window, so the
// mapped times follow a ppm-level drift without taking on the delays' jitter. The line stands
// for the earliest a frame has been seen to arrive; any constant latency from the sample
// instant to that arrival is invisible here, and the caller subtracts it if it knows it.
//
// Fixed memory; nothing allocates after construction.

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/common/time.hpp"

namespace lrodom::drivers {

struct ClockMapperConfig {
  core::TimeNs tick_ns = 1'000;  // length of one counter tick on the sensor's clock
  int counter_bits = 32;         // the counter wraps at 2^counter_bits (1..64)
  // Sensor time per sub-window. Each needs a few undelayed frames; 1 s holds hundreds at IMU
  // rates. A longer one smooths more but follows changes of drift (temperature) later.
  core::TimeNs bucket_ns = core::kNsPerSec;
  // Sub-windows in the fit (3..kMaxBuckets): 16 s of history at 1 s each.
  std::size_t bucket_count = 16;
  // A sub-window minimum this far above the fitted line is left out of the fit.
  core::TimeNs fit_tolerance_ns = 100 * core::kNsPerUs;
  // A frame this far behind the line is counted as delayed. It never moves the line anyway.
  core::TimeNs delayed_threshold_ns = core::kNsPerMs;
  // A frame this far before the line (impossible for a delayed frame: the sensor clock stepped
  // forward or the host clock back) restarts the mapper at once. Frames this far behind it for
  // jump_confirm_ns of host time restart it too (the host clock stepped forward); shorter runs
  // are a stall whose backlog arrives late, and are mapped through the line.
  core::TimeNs jump_threshold_ns = 100 * core::kNsPerMs;
  core::TimeNs jump_confirm_ns = core::kNsPerSec;
};

struct ClockMapperStats {
  std::uint64_t observations = 0;
  std::uint64_t delayed = 0;         // frames more than delayed_threshold_ns behind the line
  std::uint64_t jumps_backward = 0;  // the counter went back: the sensor restarted
  std::uint64_t jumps_early = 0;     // a frame far before the line, or times too far apart
  std::uint64_t jumps_late = 0;      // frames far behind the line for jump_confirm_ns

  std::uint64_t restarts() const noexcept { return jumps_backward + jumps_early + jumps_late; }
};

enum class ClockStatus : std::uint8_t {
  kStarted,    // first observation: mapped to its own receive time
  kTracking,   // mapped through the line
  kDelayed,    // mapped through the line; the frame itself came late (counted)
  kRestarted,  // a jump (counted by kind) restarted the mapper at this observation
};

struct ClockMapping {
  core::TimeNs host_ns = 0;  // the counter value on the host time base
  ClockStatus status = ClockStatus::kStarted;
};

class ClockMapper {
 public:
  static constexpr std::size_t kMaxBuckets = 64;
  static constexpr std::size_t kMinFitBuckets = 3;

  // Throws std::invalid_argument for a bad configuration (start-up only).
  explicit ClockMapper(const ClockMapperConfig& config);

  // Feeds one counter value (raw, as sent: wrapped) with the receive time of the frame that
  // carried it, and maps it. Values must come in the sensor's order; a counter that goes back
  // is a sensor restart.
  ClockMapping observe(std::uint64_t raw_ticks, core::TimeNs receive_ns) noexcept;

  // d(host - sensor)/d(sensor) of the fitted line, in ppm: positive when the sensor's clock
  // runs slow. 0 until kMinFitBuckets sub-windows have closed since the last (re)start.
  double skew_ppm() const noexcept { return slope_ * 1e6; }
  bool fitted() const noexcept { return closed_count_ >= kMinFitBuckets; }
  const ClockMapperStats& stats() const noexcept { return stats_; }

 private:
  // The lowest offset seen in one sub-window of sensor time. x and y count from the first
  // observation since the (re)start: x = sensor time, y = (receive - sensor time).
  struct Bucket {
    std::int64_t key = 0;  // x / bucket_ns
    std::int64_t x_ns = 0;
    std::int64_t y_ns = 0;
  };

  ClockMapping restart(std::uint64_t raw_ticks, core::TimeNs receive_ns,
                       ClockStatus status) noexcept;
  void add_point(std::int64_t x, std::int64_t y) noexcept;
  void fit() noexcept;
  double line(std::int64_t x) const noexcept {
    return y_c_ + slope_ * (static_cast<double>(x) - x_c_);
  }
  const Bucket& closed(std::size_t i) const noexcept {  // 0 = oldest
    return closed_[(closed_head_ + i) % config_.bucket_count];
  }

  ClockMapperConfig config_;
  std::uint64_t counter_mask_;

  bool started_ = false;
  core::TimeNs start_host_ns_ = 0;  // receive time of the first observation since (re)start
  std::uint64_t last_raw_ = 0;
  std::int64_t ticks_ = 0;  // unwrapped, from the first observation since (re)start
  bool late_run_ = false;   // frames far behind the line since late_since_ns_
  core::TimeNs late_since_ns_ = 0;

  Bucket open_;
  bool open_valid_ = false;
  std::array<Bucket, kMaxBuckets> closed_{};
  std::size_t closed_head_ = 0;  // index of the oldest closed bucket
  std::size_t closed_count_ = 0;

  // The offset line: y(x) = y_c_ + slope_ * (x - x_c_). Before the first fit, the lowest
  // offset seen with no slope.
  double x_c_ = 0.0;
  double y_c_ = 0.0;
  double slope_ = 0.0;

  ClockMapperStats stats_;
};

}  // namespace lrodom::drivers
