// Feeds arbitrary CAN frames through the Xsens sample assembler and its clock mapper. The input
// is a configuration byte, then records of [selector][length and time step][2-byte time delta]
// [data]: the selector picks one of the MTi's ids (or a foreign one) and the frame's flags, the
// time step moves the receive time forward, back, or to any 64-bit value, so wraps, restarts,
// delays and overflow-prone times all happen.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

#include "drivers/xsens/imu_sample_assembler.hpp"

namespace {

namespace can = lrodom::drivers::can;
namespace xs = lrodom::drivers::xsens;

constexpr std::uint32_t kIds[8] = {0x001, 0x005, 0x006, 0x011, 0x021, 0x032, 0x034, 0x123};

void check(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t knobs = data[0];
  xs::ImuSampleAssemblerConfig config;
  config.extended_ids = (knobs & 0x01) != 0;
  config.latency_ns = (knobs & 0x02) ? 1'000'000 : 0;
  if (knobs & 0x04) {  // short sub-windows and a small ring: fits and ring wraps early
    config.clock.bucket_ns = 5'000'000;
    config.clock.bucket_count = 3;
  }
  if (knobs & 0x08) config.clock.jump_confirm_ns = 1;
  xs::ImuSampleAssembler assembler(config);

  std::span<const std::uint8_t> rest(data + 1, size - 1);
  std::uint64_t receive = 1'800'000'000ULL * 1'000'000'000ULL;
  std::uint64_t mine = 0;
  std::uint64_t samples = 0;
  bool have_previous = false;
  std::int64_t previous = 0;
  std::uint64_t restarts = 0;
  while (rest.size() >= 4) {
    const std::uint8_t selector = rest[0];
    const std::uint8_t shape = rest[1];
    const auto delta = static_cast<std::int16_t>((rest[2] << 8) | rest[3]);
    rest = rest.subspan(4);

    can::CanFrame frame;
    frame.id = kIds[selector & 0x07];
    const bool extended = config.extended_ids != ((selector & 0x20) != 0);  // bit 5 flips it
    frame.flags = static_cast<std::uint8_t>(
        ((selector & 0x08) ? can::kRemote : 0) | ((selector & 0x10) ? can::kFd : 0) |
        (extended ? can::kExtendedId : 0) | ((selector & 0x80) ? can::kError : 0));
    frame.bus = (selector & 0x40) ? 1 : 0;
    std::size_t len = shape & 0x0F;
    if (len > 8) {
      frame.raw_dlc = static_cast<std::uint8_t>(len);
      len = 8;
    }
    len = len < rest.size() ? len : rest.size();
    frame.len = static_cast<std::uint8_t>(len);
    std::memcpy(frame.data.data(), rest.data(), len);
    rest = rest.subspan(len);

    // Wrapping arithmetic: the harness's own time may overflow, the assembler's must not.
    const auto step = static_cast<std::uint64_t>(static_cast<std::int64_t>(delta));
    switch (shape >> 4) {
      case 15:  // anywhere: the data bytes, zero-padded, as a 64-bit time
        std::memcpy(&receive, frame.data.data(), sizeof receive);
        break;
      case 14:  // back by up to 32 s, or forward as far
        receive -= step * 1'000'000;
        break;
      default:  // forward by up to ~33 ms, or ~1 s
        receive += (step + 32768) * ((shape >> 4) == 13 ? 16'000 : 500);
        break;
    }
    frame.time_ns = static_cast<std::int64_t>(receive);

    const xs::FrameResult r = assembler.add_frame(frame);
    if (r.outcome != xs::FrameOutcome::kNotMine) ++mine;
    check((r.outcome == xs::FrameOutcome::kDropped) == (r.reason != xs::DropReason::kNone));
    if (r.outcome == xs::FrameOutcome::kSampleComplete) {
      ++samples;
      const lrodom::core::ImuSample& s = assembler.completed();
      for (double w : s.gyro_radps) check(std::fabs(w) <= config.max_rate_of_turn_radps);
      for (double a : s.accel_mps2) check(std::fabs(a) <= config.max_acceleration_mps2);
      for (double q : s.orientation_wxyz) check(q >= -1.0 && q <= 1.0);
      // Time order holds between samples unless the clock mapper restarted in between.
      const std::uint64_t now_restarts = assembler.stats().clock.restarts();
      check(!have_previous || now_restarts != restarts || s.time_ns > previous);
      have_previous = true;
      previous = s.time_ns;
      restarts = now_restarts;
    }
  }
  const xs::ImuAssemblerStats& st = assembler.stats();
  check(st.frames == mine);
  check(st.samples == samples);
  check(st.clock.observations <= st.frames);
  return 0;
}
