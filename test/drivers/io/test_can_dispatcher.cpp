// One bus's frames to its decoders: a bus carrying a radar, an IMU and a stranger, with error
// frames, against the values the stream was built with.

#include <gtest/gtest.h>

#include <cmath>

#include "drivers/io/can_dispatcher.hpp"
#include "test/drivers/io/can_test_streams.hpp"

namespace lrodom::drivers::io {
namespace {

CanBusConfig radar_and_imu(std::uint8_t bus = 0) {
  CanBusConfig c;
  c.bus = bus;
  c.radar = smartmicro::RadarCycleConfig{};
  c.imu = xsens::ImuSampleAssemblerConfig{};
  return c;
}

can::CanFrame on_bus(can::CanFrame f, std::uint8_t bus) {
  f.bus = bus;
  return f;
}

TEST(CanDispatcher, RadarCyclesAndImuSamplesComeOutWithTheirValues) {
  const test::MixedBus stream = test::mixed_bus(4);
  CanDispatcher d(radar_and_imu());
  int scans = 0;
  int samples = 0;
  for (const can::CanFrame& f : stream.frames) {
    switch (d.dispatch(f)) {
      case DispatchOutcome::kRadarScan: {
        const core::RadarScan& s = d.radar_scan();
        ASSERT_EQ(s.count, 5);
        EXPECT_EQ(s.cycle_count, static_cast<std::uint32_t>(scans));
        for (int i = 0; i < 5; ++i) {
          EXPECT_NEAR(s.points[i].range_m, 10.0 + i, 0.02);  // 4 cm steps
          EXPECT_NEAR(s.points[i].azimuth_rad, 5.0 * i * M_PI / 180.0, 0.0015);  // 0.16 deg steps
        }
        ++scans;
        break;
      }
      case DispatchOutcome::kImuSample: {
        const core::ImuSample& s = d.imu_sample();
        EXPECT_DOUBLE_EQ(s.gyro_radps[2], 1.0);           // 512 / 512
        EXPECT_DOUBLE_EQ(s.accel_mps2[2], 2511.0 / 256.0);  // 9.80859
        EXPECT_DOUBLE_EQ(s.gyro_radps[0], 0.0);
        ++samples;
        break;
      }
      case DispatchOutcome::kNothing:
        break;
    }
  }
  EXPECT_EQ(scans, stream.radar_cycles);
  EXPECT_EQ(samples, stream.imu_groups);
  const CanDispatchStats& s = d.stats();
  EXPECT_EQ(s.frames, stream.frames.size());
  EXPECT_EQ(s.radar_frames, 4u * (3 + 2 * 5));
  EXPECT_EQ(s.imu_frames, 4u * 10 * 4);
  EXPECT_EQ(s.unclaimed_frames, 4u);
  ASSERT_EQ(s.unclaimed.count, 1u);
  EXPECT_EQ(s.unclaimed.entries[0].id, 0x123u);
  EXPECT_EQ(s.unclaimed.entries[0].frames, 4u);
}

TEST(CanDispatcher, ErrorFramesAreDecodedIntoCounters) {
  CanDispatcher d(radar_and_imu());
  can::CanFrame bus_off;
  bus_off.flags = can::kError;
  bus_off.id = 0x40;  // CAN_ERR_BUSOFF
  bus_off.len = 8;
  can::CanFrame overflow = bus_off;
  overflow.id = 0x04;     // CAN_ERR_CRTL
  overflow.data[1] = 0x11;  // CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_RX_PASSIVE
  EXPECT_EQ(d.dispatch(bus_off), DispatchOutcome::kNothing);
  EXPECT_EQ(d.dispatch(overflow), DispatchOutcome::kNothing);
  EXPECT_EQ(d.stats().errors.error_frames, 2u);
  EXPECT_EQ(d.stats().errors.bus_off, 1u);
  EXPECT_EQ(d.stats().errors.controller_rx_overflow, 1u);
  EXPECT_EQ(d.stats().errors.error_passive, 1u);
  EXPECT_EQ(d.stats().unclaimed_frames, 0u);
}

TEST(CanDispatcher, FramesOfAnotherBusAreNotItsOwn) {
  const test::MixedBus stream = test::mixed_bus(1);
  CanDispatcher d(radar_and_imu(1));
  for (const can::CanFrame& f : stream.frames) EXPECT_EQ(d.dispatch(f), DispatchOutcome::kNothing);
  EXPECT_EQ(d.stats().other_bus, stream.frames.size());
  int scans = 0;
  for (const can::CanFrame& f : stream.frames) {
    scans += d.dispatch(on_bus(f, 1)) == DispatchOutcome::kRadarScan ? 1 : 0;
  }
  EXPECT_EQ(scans, 1);
}

TEST(CanDispatcher, ManyStrangersAreTrackedUpToTheTableThenSummed) {
  CanDispatcher d(radar_and_imu());
  for (std::uint32_t id = 0x100; id < 0x100 + 20; ++id) {
    d.dispatch(test::smartmicro::classic_frame(id, {}, 0));
    d.dispatch(test::smartmicro::classic_frame(id, {}, 0));
  }
  can::CanFrame ext = test::smartmicro::classic_frame(0x400, {}, 0);
  ext.flags = can::kExtendedId;  // 29-bit 0x400 is not the radar's 11-bit 0x400
  d.dispatch(ext);
  EXPECT_EQ(d.stats().unclaimed.count, UnclaimedIds::kTrackedIds);
  EXPECT_EQ(d.stats().unclaimed.entries[0].frames, 2u);
  EXPECT_EQ(d.stats().unclaimed.untracked_frames, 2u * 4 + 1);
  EXPECT_EQ(d.stats().unclaimed_frames, 41u);
  EXPECT_EQ(d.stats().radar_frames, 0u);
}

TEST(CanDispatcher, OverlappingIdsAreRefused) {
  CanBusConfig c = radar_and_imu();
  c.radar->base_id = 0x000;  // targets on 0x001..0x0FF: the IMU's ids
  try {
    CanDispatcher d(c);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "bus 0: imu id 0x001 lies in the radar's ids 0x000..0x0FF");
  }
  c.imu->extended_ids = true;  // 29-bit IMU ids cannot collide with the radar's 11-bit ones
  EXPECT_NO_THROW(CanDispatcher{c});
}

// Whether the kernel would pass `id` (standard) through any of the filters, by the rule of
// CAN_RAW_FILTER: (received id & mask) == (filter id & mask).
bool passes(const std::vector<SocketCanFilter>& filters, std::uint32_t id) {
  for (const auto& f : filters) {
    if (!f.extended && (id & f.mask) == (f.id & f.mask)) return true;
  }
  return false;
}

TEST(KernelFilters, PassExactlyTheClaimedIds) {
  for (std::uint32_t base : {0x400u, 0x401u, 0x555u, 0x700u, 0x000u}) {
    CanBusConfig c;
    c.radar = smartmicro::RadarCycleConfig{};
    c.radar->base_id = base;
    c.imu = xsens::ImuSampleAssemblerConfig{};
    c.imu->extended_ids = true;  // out of the way of every radar base
    const auto filters = kernel_filters(c);
    for (std::uint32_t id = 0; id <= 0x7FF; ++id) {
      const bool claimed = id >= base && id <= base + 255;
      EXPECT_EQ(passes(filters, id), claimed) << "base " << base << " id " << id;
    }
    if (base == 0x400) {
      EXPECT_EQ(filters.size(), 1u + 7u);  // 0x400/0x700, then the seven IMU ids
    }
  }
  CanBusConfig imu_only;
  imu_only.imu = xsens::ImuSampleAssemblerConfig{};
  const auto filters = kernel_filters(imu_only);
  for (std::uint32_t id = 0; id <= 0x7FF; ++id) {
    const bool claimed = id == 0x001 || id == 0x005 || id == 0x006 || id == 0x011 ||
                         id == 0x021 || id == 0x032 || id == 0x034;
    EXPECT_EQ(passes(filters, id), claimed) << id;
  }
}

}  // namespace
}  // namespace lrodom::drivers::io
