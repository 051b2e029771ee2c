// Feeds arbitrary bytes through the smartmicro cycle assembler. The input is a configuration
// byte followed by frames of 9 bytes each: an id offset from the base id (so every byte value is
// one of the radar's ids, header or target) and the 8 data bytes. A shorter last record becomes
// a frame with fewer data bytes. Checks what must hold whatever the bus carries: results are
// consistent, completed scans hold exactly the announced targets, points are geometrically sane
// and stamped with their cycle's mux-0 time.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "drivers/smartmicro/radar_cycle_assembler.hpp"

namespace {

namespace sm = lrodom::drivers::smartmicro;
using lrodom::core::TimeNs;

constexpr std::uint32_t kBase = 0x400;
constexpr std::size_t kRecord = 1 + sm::kFrameBytes;

void check_scan(const lrodom::core::RadarScan& scan, TimeNs expected_time) {
  if (scan.count != scan.announced_targets || scan.count > sm::kMaxTargets) __builtin_trap();
  if (scan.time_ns != expected_time) __builtin_trap();
  for (std::size_t i = 0; i < scan.count; ++i) {
    const lrodom::core::RadarPoint& p = scan.points[i];
    // 13 bits of 0.04 m; angles within +-82 deg azimuth and +-21 deg elevation.
    if (!(p.range_m >= 0.0F && p.range_m <= 327.65F)) __builtin_trap();
    const float slack = 1e-3F * (1.0F + p.range_m);
    if (std::fabs(std::hypot(p.x, p.y, p.z) - p.range_m) > slack) __builtin_trap();
    if (!(p.x >= -slack)) __builtin_trap();  // never behind the sensor
    if (!(std::fabs(p.radial_speed_mps) <= 164.0F)) __builtin_trap();
    if (!(p.snr_db >= -127.5F && p.snr_db <= 255.0F)) __builtin_trap();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t knobs = data[0];
  sm::RadarCycleConfig config;
  config.base_id = kBase;
  config.layout = (knobs & 0x01) ? sm::TargetLayout::kV8 : sm::TargetLayout::kV5;
  config.flip_azimuth = (knobs & 0x02) != 0;
  config.latency_ns = (knobs >> 2) * 1'000'000LL;
  sm::RadarCycleAssembler assembler(config);

  TimeNs now = 1'700'000'000LL * 1'000'000'000LL;
  TimeNs last_mux0 = 0;
  std::uint64_t completes = 0;
  std::uint64_t drops = 0;
  for (std::size_t at = 1; at < size; at += kRecord) {
    const std::size_t n = size - at < kRecord ? size - at : kRecord;
    lrodom::drivers::can::CanFrame frame;
    frame.time_ns = now;
    frame.id = kBase + data[at];
    frame.len = static_cast<std::uint8_t>(n - 1);
    for (std::size_t i = 1; i < n; ++i) frame.data[i - 1] = data[at + i];
    now += 40'000 + 1'000 * data[at];

    const bool mux0 =
        frame.id == kBase && frame.len == sm::kFrameBytes && (frame.data[7] >> 6) == 0;
    if (mux0) last_mux0 = frame.time_ns;
    const sm::FrameResult r = assembler.add_frame(frame);
    switch (r.outcome) {
      case sm::FrameOutcome::kNotMine:
        __builtin_trap();  // every id here is the radar's
      case sm::FrameOutcome::kCycleComplete:
        ++completes;
        check_scan(assembler.completed(), last_mux0 - config.latency_ns);
        break;
      case sm::FrameOutcome::kCycleDropped:
        ++drops;
        if (r.reason == sm::DropReason::kNone) __builtin_trap();
        break;
      case sm::FrameOutcome::kIgnored:
      case sm::FrameOutcome::kConsumed:
        break;
    }
    if (r.outcome != sm::FrameOutcome::kCycleDropped && r.reason != sm::DropReason::kNone) {
      __builtin_trap();
    }
  }
  const sm::RadarCycleStats& s = assembler.stats();
  if (s.cycles_complete != completes || s.dropped.total() != drops) __builtin_trap();
  return 0;
}
