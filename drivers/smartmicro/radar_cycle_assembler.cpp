#include "drivers/smartmicro/radar_cycle_assembler.hpp"

#include <stdexcept>
#include <string>

#include "drivers/smartmicro/target_point.hpp"

namespace lrodom::drivers::smartmicro {

RadarCycleAssembler::RadarCycleAssembler(const RadarCycleConfig& config) : config_(config) {
  if (config.base_id > can::kStandardIdMask - kMaxTargets) {
    throw std::invalid_argument(
        "base_id: " + std::to_string(config.base_id) +
        " leaves no room for 255 target ids (allowed: 0..1792, i.e. up to 0x700)");
  }
  if (config.latency_ns < 0) {
    throw std::invalid_argument("latency_ns: " + std::to_string(config.latency_ns) +
                                " is negative (allowed: 0 or more)");
  }
}

FrameResult RadarCycleAssembler::add_frame(const can::CanFrame& frame) noexcept {
  // An error frame's id holds error class bits and an extended id is another node's 29-bit
  // identifier, whatever its numeric value: neither is this radar's.
  if (frame.error() || frame.extended() || !claims(frame.id)) return {};
  if (config_.bus && frame.bus != *config_.bus) return {};
  if (frame.fd()) {
    ++stats_.fd_frames;
    return {FrameOutcome::kIgnored};
  }
  if (frame.remote()) {
    ++stats_.remote_frames;
    return {FrameOutcome::kIgnored};
  }
  // raw_dlc != 0 is a DLC of 9..15: legal on the wire, but never what this sensor sends.
  if (frame.len != kFrameBytes || frame.raw_dlc != 0) {
    ++stats_.wrong_dlc_frames;
    return due_ == Due::kMux0 ? FrameResult{FrameOutcome::kIgnored}
                              : drop_cycle(DropReason::kWrongDlc);
  }
  const FrameBytes bytes(frame.data.data(), kFrameBytes);
  if (frame.id == config_.base_id) return add_header(bytes, frame.time_ns);
  return add_target(frame.id - config_.base_id - 1, bytes);
}

FrameResult RadarCycleAssembler::add_header(FrameBytes bytes, core::TimeNs receive_ns) noexcept {
  const HeaderFrame header = decode_header(bytes);
  if (header.mux == 0) {
    if (due_ == Due::kMux0) return start_cycle(header, receive_ns);
    // The old cycle is lost, but this frame opens the next one, which must not be lost too.
    const FrameResult dropped = drop_cycle(DropReason::kNewHeaderBeforeCompletion);
    start_cycle(header, receive_ns);
    return dropped;
  }
  if (due_ == Due::kMux0) return skip();
  if (due_ == Due::kMux1 && header.mux == 1) {
    headers_[filling()].mux1_word = header.word;
    due_ = Due::kMux2;
    return consume();
  }
  if (due_ == Due::kMux2 && header.mux == 2) {
    headers_[filling()].mux2_word = header.word;
    due_ = Due::kPartA;
    if (scans_[filling()].announced_targets == 0) return complete_cycle();
    return consume();
  }
  return drop_cycle(DropReason::kHeaderOutOfOrder);
}

FrameResult RadarCycleAssembler::add_target(std::uint32_t index, FrameBytes bytes) noexcept {
  if (due_ == Due::kMux0) return skip();
  if (due_ == Due::kMux1 || due_ == Due::kMux2) return drop_cycle(DropReason::kHeaderOutOfOrder);
  core::RadarScan& scan = scans_[filling()];
  if (index >= scan.announced_targets) return drop_cycle(DropReason::kTargetBeyondCount);

  // Frames are ordered (target, part): one before the due frame has been seen already, one after
  // it means the due frame was lost.
  const TargetPart part = target_part(bytes);
  const TargetPart due_part = due_ == Due::kPartA ? TargetPart::kA : TargetPart::kB;
  if (index < next_target_ || (index == next_target_ && part < due_part)) {
    return drop_cycle(DropReason::kTargetRepeated);
  }
  if (index > next_target_ || part > due_part) return drop_cycle(DropReason::kTargetMissing);

  if (part == TargetPart::kA) {
    pending_a_ = decode_target_part_a(bytes, config_.layout);
    due_ = Due::kPartB;
    return consume();
  }
  scan.points[scan.count++] =
      to_radar_point(pending_a_, decode_target_part_b(bytes), config_.flip_azimuth);
  ++next_target_;
  due_ = Due::kPartA;
  if (next_target_ == scan.announced_targets) return complete_cycle();
  return consume();
}

FrameResult RadarCycleAssembler::start_cycle(const HeaderFrame& header,
                                             core::TimeNs receive_ns) noexcept {
  core::RadarScan& scan = scans_[filling()];
  scan.time_ns = receive_ns - config_.latency_ns;
  scan.cycle_count = header.cycle_count;
  scan.cycle_duration_s = header.cycle_duration_s;
  scan.announced_targets = header.target_count;
  scan.count = 0;
  headers_[filling()] = CycleHeader{header};
  next_target_ = 0;
  due_ = Due::kMux1;
  return consume();
}

FrameResult RadarCycleAssembler::complete_cycle() noexcept {
  ++stats_.frames_consumed;
  ++stats_.cycles_complete;
  completed_ = 1 - completed_;
  stats_.targets += scans_[completed_].count;
  due_ = Due::kMux0;
  return {FrameOutcome::kCycleComplete};
}

FrameResult RadarCycleAssembler::drop_cycle(DropReason reason) noexcept {
  CycleDropCounts& d = stats_.dropped;
  switch (reason) {
    case DropReason::kNone:
      break;
    case DropReason::kHeaderOutOfOrder:
      ++d.header_out_of_order;
      break;
    case DropReason::kTargetBeyondCount:
      ++d.target_beyond_count;
      break;
    case DropReason::kTargetRepeated:
      ++d.target_repeated;
      break;
    case DropReason::kTargetMissing:
      ++d.target_missing;
      break;
    case DropReason::kNewHeaderBeforeCompletion:
      ++d.new_header_before_completion;
      break;
    case DropReason::kWrongDlc:
      ++d.wrong_dlc;
      break;
  }
  due_ = Due::kMux0;
  return {FrameOutcome::kCycleDropped, reason};
}

FrameResult RadarCycleAssembler::skip() noexcept {
  ++stats_.frames_skipped;
  return {FrameOutcome::kIgnored};
}

FrameResult RadarCycleAssembler::consume() noexcept {
  ++stats_.frames_consumed;
  return {FrameOutcome::kConsumed};
}

}  // namespace lrodom::drivers::smartmicro
