#pragma once
// Joins the target-list frames of a smartmicro radar into one RadarScan per measurement cycle.
//
// Expected order on the bus, and nothing else: the three header frames on the base id with mux
// 0, 1, 2; then for each announced target i = 0, 1, ... in increasing order its part A and then
// its part B, both on id base + 1 + i. The cycle completes with the last target's part B, or at
// mux 2 when it announces no targets. There is no tolerance: any other frame on our ids while a
// cycle is open drops the cycle, counted by reason, and frames are then skipped until the next
// mux 0. Strict because the sensor sends the list in this order and CAN delivers in order, so a
// deviation means lost or foreign frames, and a partial target list would bias the ego-velocity
// estimate without anyone noticing. Should a firmware send part B first, every cycle drops with
// kTargetMissing at target 0: an unmistakable counter signature.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "core/common/radar_scan.hpp"
#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"
#include "drivers/smartmicro/frame_result.hpp"
#include "drivers/smartmicro/target_list_decoder.hpp"

namespace lrodom::drivers::smartmicro {

// Targets have ids base + 1 .. base + 255, so the header's 8-bit count always fits a scan.
inline constexpr std::uint32_t kMaxTargets = 255;
static_assert(kMaxTargets <= core::RadarScan::kCapacity);

struct RadarCycleConfig {
  std::uint32_t base_id = 0x400;  // the header's 11-bit id; at most 0x7FF - kMaxTargets
  TargetLayout layout = TargetLayout::kV5;
  // Subtracted from the mux-0 receive time to give the scan's time. The sensor sends its list
  // after the measurement ends, so the true value is positive, but it depends on the sensor's mode
  // and must be measured; 0 (the receive time itself) until it is.
  core::TimeNs latency_ns = 0;
  bool flip_azimuth = false;        // sensor reports azimuth positive to the right
  std::optional<std::uint8_t> bus;  // only frames from this CanFrame::bus; any bus when unset
};

struct CycleDropCounts {
  std::uint64_t header_out_of_order = 0;
  std::uint64_t target_beyond_count = 0;
  std::uint64_t target_repeated = 0;
  std::uint64_t target_missing = 0;
  std::uint64_t new_header_before_completion = 0;
  std::uint64_t wrong_dlc = 0;

  std::uint64_t total() const noexcept {
    return header_out_of_order + target_beyond_count + target_repeated + target_missing +
           new_header_before_completion + wrong_dlc;
  }
};

struct RadarCycleStats {
  std::uint64_t cycles_complete = 0;
  std::uint64_t targets = 0;           // in completed cycles
  std::uint64_t frames_consumed = 0;   // frames that joined a cycle, a mux 0 after a drop included
  std::uint64_t frames_skipped = 0;    // valid frames with no cycle open (start-up, after a drop)
  std::uint64_t wrong_dlc_frames = 0;  // all of them, whether or not a cycle was open
  std::uint64_t remote_frames = 0;     // remote requests on our ids (another node asking)
  std::uint64_t fd_frames = 0;         // CAN FD frames on our ids: the sensor speaks classic CAN
  CycleDropCounts dropped;
};

// The header frames of one cycle: mux 0 decoded, mux 1 and 2 as their raw words.
struct CycleHeader {
  HeaderFrame cycle;
  std::uint64_t mux1_word = 0;
  std::uint64_t mux2_word = 0;
};

class RadarCycleAssembler {
 public:
  // Throws std::invalid_argument for a bad configuration (start-up only).
  explicit RadarCycleAssembler(const RadarCycleConfig& config);

  FrameResult add_frame(const can::CanFrame& frame) noexcept;

  // The last completed cycle, valid from a kCycleComplete result until the next one (an empty scan
  // before the first). Frames of the following cycle do not touch it.
  const core::RadarScan& completed() const noexcept { return scans_[completed_]; }
  const CycleHeader& completed_header() const noexcept { return headers_[completed_]; }

  // Whether the 11-bit id is one of this radar's (base .. base + 255), for the CAN dispatcher.
  bool claims(std::uint32_t id) const noexcept {
    return id >= config_.base_id && id - config_.base_id <= kMaxTargets;
  }

  // The time of the cycle being received (its header seen, not yet complete or dropped), if any:
  // the watermark of the radar's stream cannot pass it until it is done.
  std::optional<core::TimeNs> open_cycle_time() const noexcept {
    if (due_ == Due::kMux0) return std::nullopt;
    return scans_[filling()].time_ns;
  }

  const RadarCycleStats& stats() const noexcept { return stats_; }
  const RadarCycleConfig& config() const noexcept { return config_; }

 private:
  enum class Due : std::uint8_t { kMux0, kMux1, kMux2, kPartA, kPartB };

  FrameResult add_header(FrameBytes bytes, core::TimeNs receive_ns) noexcept;
  FrameResult add_target(std::uint32_t index, FrameBytes bytes) noexcept;
  FrameResult start_cycle(const HeaderFrame& header, core::TimeNs receive_ns) noexcept;
  FrameResult complete_cycle() noexcept;
  FrameResult drop_cycle(DropReason reason) noexcept;
  FrameResult skip() noexcept;
  FrameResult consume() noexcept;
  std::size_t filling() const noexcept { return 1 - completed_; }

  RadarCycleConfig config_;
  Due due_ = Due::kMux0;
  std::uint32_t next_target_ = 0;  // index of the target due
  TargetPartA pending_a_{};        // part A of target next_target_, waiting for its part B
  // Double-buffered so completed() stays intact while the next cycle is assembled.
  std::array<core::RadarScan, 2> scans_{};
  std::array<CycleHeader, 2> headers_{};
  std::size_t completed_ = 0;  // index of the completed buffer; the other is being filled
  RadarCycleStats stats_;
};

}  // namespace lrodom::drivers::smartmicro
