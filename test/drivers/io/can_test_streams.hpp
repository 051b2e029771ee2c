#pragma once
// A CAN bus as the vehicle's would carry it, for the dispatcher and driver-thread tests: radar
// cycles (smartmicro layout) and IMU groups (Xsens MTi) interleaved with frames nobody claims,
// with the values every decoded item must have. Also the candump text of such a bus.

#include <cstdio>
#include <string>
#include <vector>

#include "drivers/can/can_frame.hpp"
#include "test/drivers/smartmicro/target_list_encoder.hpp"
#include "test/drivers/xsens/mti_test_stream.hpp"

namespace lrodom::test {

struct MixedBus {
  std::vector<drivers::can::CanFrame> frames;
  int radar_cycles = 0;
  int imu_groups = 0;
};

// `cycles` radar cycles of 5 targets at 20 Hz and 200 Hz IMU groups between them. Target i of
// every cycle is at range 10 + i m, azimuth 5 i deg; every IMU sample turns at +1 rad/s about z
// (raw 512) and feels +9.80859 m/s^2 along z (raw 2511).
inline MixedBus mixed_bus(int cycles, core::TimeNs start_ns = 1'800'000'000LL * core::kNsPerSec) {
  MixedBus bus;
  constexpr core::TimeNs kRadarPeriod = 50 * core::kNsPerMs;
  constexpr core::TimeNs kImuPeriod = 5 * core::kNsPerMs;
  std::uint32_t sample_ticks = 1000;
  std::uint16_t group = 0;
  for (int c = 0; c < cycles; ++c) {
    const core::TimeNs t0 = start_ns + c * kRadarPeriod;
    for (int g = 0; g < 10; ++g) {  // 10 IMU groups per radar cycle
      const core::TimeNs t = t0 + g * kImuPeriod;
      bus.frames.push_back(mti_u32_frame(0x005, sample_ticks, t));
      bus.frames.push_back(mti_int16_frame(0x006, {group}, t + 130'000));
      bus.frames.push_back(mti_int16_frame(0x032, {0, 0, 512}, t + 260'000));
      bus.frames.push_back(mti_int16_frame(0x034, {0, 0, 2511}, t + 390'000));
      sample_ticks += 50;  // 5 ms in 100 us ticks
      ++group;
      ++bus.imu_groups;
      if (g == 3) {
        // A frame of another node on the bus.
        bus.frames.push_back(smartmicro::classic_frame(0x123, {1, 2, 3, 4, 5, 6, 7, 8}, t + 500'000));
      }
    }
    std::vector<smartmicro::Target> targets;
    for (int i = 0; i < 5; ++i) {
      smartmicro::Target tg;
      tg.range_m = 10.0 + i;
      tg.azimuth_deg = 5.0 * i;
      tg.radial_speed_mps = -1.0;
      tg.rcs_dbsm = 5.0;
      tg.power_db = 80;
      tg.noise_db = 40;
      tg.elevation_deg = 0;
      targets.push_back(tg);
    }
    smartmicro::CycleInfo info;
    info.cycle_duration_s = 0.050;
    info.cycle_count = static_cast<std::uint32_t>(c);
    // The list goes out after the IMU's tenth group of the period.
    const auto cycle = smartmicro::cycle_frames(0x400, info, targets, t0 + 47 * core::kNsPerMs,
                                                10 * core::kNsPerUs);
    bus.frames.insert(bus.frames.end(), cycle.begin(), cycle.end());
    ++bus.radar_cycles;
  }
  return bus;
}

// The candump -l line of a frame on interface `iface`.
inline std::string candump_line(const drivers::can::CanFrame& f, const char* iface = "can0") {
  char head[64];
  std::snprintf(head, sizeof head, "(%lld.%06lld) %s ",
                static_cast<long long>(f.time_ns / core::kNsPerSec),
                static_cast<long long>(f.time_ns % core::kNsPerSec / 1000), iface);
  std::string line = head;
  char id[16];
  if (f.error()) {
    std::snprintf(id, sizeof id, "%08X#", f.id | 0x20000000u);
  } else if (f.extended()) {
    std::snprintf(id, sizeof id, "%08X#", f.id);
  } else {
    std::snprintf(id, sizeof id, "%03X#", f.id);
  }
  line += id;
  for (std::size_t i = 0; i < f.len; ++i) {
    char byte[4];
    std::snprintf(byte, sizeof byte, "%02X", f.data[i]);
    line += byte;
  }
  return line + "\n";
}

}  // namespace lrodom::test
