// Error frames decoded against frames computed by hand from linux/can/error.h.

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "drivers/can/can_error.hpp"
#include "drivers/can/can_frame.hpp"

namespace lrodom::drivers::can {
namespace {

CanFrame error_frame(std::uint32_t classes, std::initializer_list<std::uint8_t> data) {
  CanFrame frame;
  frame.flags = kError;
  frame.id = classes;
  frame.len = static_cast<std::uint8_t>(data.size());
  std::size_t at = 0;
  for (const std::uint8_t b : data) frame.data[at++] = b;
  return frame;
}

std::vector<std::string> nonzero_counters(const CanErrorCounters& counters) {
  std::vector<std::string> names;
  counters.for_each_counter([&names](const char* name, std::uint64_t value) {
    if (value != 0) names.emplace_back(name);
  });
  return names;
}

TEST(CanError, DataFramesAreNotErrorFrames) {
  CanFrame frame;
  frame.id = 0x40;  // the bus-off class bit, but no kError flag
  EXPECT_FALSE(decode_error_frame(frame).has_value());
}

TEST(CanError, BusOff) {
  // id 0x040 (CAN_ERR_BUSOFF), DLC 8, data all zero: what a driver sends when it goes bus-off.
  const std::optional<CanErrorReport> report =
      decode_error_frame(error_frame(0x040, {0, 0, 0, 0, 0, 0, 0, 0}));
  ASSERT_TRUE(report.has_value());
  EXPECT_TRUE(report->bus_off);
  EXPECT_FALSE(report->controller);
  EXPECT_FALSE(report->restarted);
  EXPECT_FALSE(report->has_error_counts);

  CanErrorCounters counters;
  counters.count(*report);
  EXPECT_EQ(nonzero_counters(counters), (std::vector<std::string>{"error_frames", "bus_off"}));
}

TEST(CanError, ControllerRxOverflowAndErrorPassiveInOneFrame) {
  // Classes 0x204: CAN_ERR_CRTL (0x004) | CAN_ERR_CNT (0x200).
  // data[1] = 0x31: CAN_ERR_CRTL_RX_OVERFLOW (0x01) | RX_PASSIVE (0x10) | TX_PASSIVE (0x20).
  // data[6] = 0x80: TX error counter 128; data[7] = 0x85: RX error counter 133.
  const std::optional<CanErrorReport> report =
      decode_error_frame(error_frame(0x204, {0, 0x31, 0, 0, 0, 0, 0x80, 0x85}));
  ASSERT_TRUE(report.has_value());
  EXPECT_TRUE(report->controller);
  EXPECT_TRUE(report->controller_rx_overflow);
  EXPECT_FALSE(report->controller_tx_overflow);
  EXPECT_TRUE(report->rx_passive);
  EXPECT_TRUE(report->tx_passive);
  EXPECT_FALSE(report->rx_warning);
  EXPECT_FALSE(report->tx_warning);
  EXPECT_FALSE(report->back_to_error_active);
  EXPECT_TRUE(report->has_error_counts);
  EXPECT_EQ(report->tx_error_count, 128);
  EXPECT_EQ(report->rx_error_count, 133);

  CanErrorCounters counters;
  counters.count(*report);
  EXPECT_EQ(counters.error_passive, 1u);  // one frame, however many passive bits it carries
  EXPECT_EQ(nonzero_counters(counters),
            (std::vector<std::string>{"error_frames", "controller_rx_overflow", "error_passive",
                                      "last_tx_error_count", "last_rx_error_count"}));
  EXPECT_EQ(counters.last_tx_error_count, 128u);
  EXPECT_EQ(counters.last_rx_error_count, 133u);
}

TEST(CanError, WarningsTxOverflowAndRecovery) {
  // data[1] = 0x0E: TX_OVERFLOW (0x02) | RX_WARNING (0x04) | TX_WARNING (0x08); then 0x40: ACTIVE.
  CanErrorCounters counters;
  const std::optional<CanErrorReport> warning =
      decode_error_frame(error_frame(0x004, {0, 0x0E, 0, 0, 0, 0, 0, 0}));
  ASSERT_TRUE(warning.has_value());
  EXPECT_TRUE(warning->controller_tx_overflow);
  EXPECT_TRUE(warning->rx_warning);
  EXPECT_TRUE(warning->tx_warning);
  counters.count(*warning);
  const std::optional<CanErrorReport> active =
      decode_error_frame(error_frame(0x004, {0, 0x40, 0, 0, 0, 0, 0, 0}));
  ASSERT_TRUE(active.has_value());
  EXPECT_TRUE(active->back_to_error_active);
  counters.count(*active);
  EXPECT_EQ(nonzero_counters(counters),
            (std::vector<std::string>{"error_frames", "controller_tx_overflow", "error_warning",
                                      "back_to_error_active"}));
  EXPECT_EQ(counters.error_frames, 2u);
  EXPECT_EQ(counters.error_warning, 1u);
}

TEST(CanError, ProtocolViolationWithTypeAndLocation) {
  // Classes 0x088: CAN_ERR_PROT (0x008) | CAN_ERR_BUSERROR (0x080), as a controller reports a
  // bus error. data[2] = 0x84: CAN_ERR_PROT_STUFF (0x04) | CAN_ERR_PROT_TX (0x80);
  // data[3] = 0x0A: CAN_ERR_PROT_LOC_DATA.
  const std::optional<CanErrorReport> report =
      decode_error_frame(error_frame(0x088, {0, 0, 0x84, 0x0A, 0, 0, 0, 0}));
  ASSERT_TRUE(report.has_value());
  EXPECT_TRUE(report->protocol);
  EXPECT_TRUE(report->bus_error);
  EXPECT_EQ(report->protocol_type, 0x84);
  EXPECT_EQ(report->protocol_location, 0x0A);
  CanErrorCounters counters;
  counters.count(*report);
  EXPECT_EQ(nonzero_counters(counters),
            (std::vector<std::string>{"error_frames", "protocol", "bus_error"}));
}

TEST(CanError, ArbitrationTransceiverAckTimeoutRestartAndUnknownClasses) {
  // Classes 0x533: TX_TIMEOUT 0x001 | LOSTARB 0x002 | TRX 0x010 | ACK 0x020 | RESTARTED 0x100,
  // plus 0x400, which linux/can/error.h does not define.
  // data[0] = 17: arbitration lost in bit 17; data[4] = 0x70: CAN_ERR_TRX_CANL_SHORT_TO_GND.
  const std::optional<CanErrorReport> report =
      decode_error_frame(error_frame(0x533, {17, 0, 0, 0, 0x70, 0, 0, 0}));
  ASSERT_TRUE(report.has_value());
  EXPECT_TRUE(report->tx_timeout);
  EXPECT_TRUE(report->lost_arbitration);
  EXPECT_EQ(report->lost_arbitration_bit, 17);
  EXPECT_TRUE(report->transceiver);
  EXPECT_EQ(report->transceiver_status, 0x70);
  EXPECT_TRUE(report->no_ack);
  EXPECT_TRUE(report->restarted);
  EXPECT_FALSE(report->bus_off);
  EXPECT_EQ(report->unknown_classes, 0x400u);
  CanErrorCounters counters;
  counters.count(*report);
  EXPECT_EQ(nonzero_counters(counters),
            (std::vector<std::string>{"error_frames", "restarted", "lost_arbitration",
                                      "transceiver", "no_ack", "tx_timeout", "unknown_class"}));
}

TEST(CanError, DetailBytesOfAbsentClassesAreIgnored) {
  // Only bus-off is set; the controller byte and the counters must not be read.
  const std::optional<CanErrorReport> report =
      decode_error_frame(error_frame(0x040, {5, 0x31, 0x84, 0x0A, 0x70, 0, 0x80, 0x85}));
  ASSERT_TRUE(report.has_value());
  EXPECT_EQ(report->lost_arbitration_bit, 0);
  EXPECT_FALSE(report->controller_rx_overflow);
  EXPECT_EQ(report->protocol_type, 0);
  EXPECT_EQ(report->transceiver_status, 0);
  EXPECT_FALSE(report->has_error_counts);
  EXPECT_EQ(report->tx_error_count, 0);

  CanErrorCounters counters;
  counters.last_tx_error_count = 99;
  counters.count(*report);
  EXPECT_EQ(counters.last_tx_error_count, 99u);  // kept: this frame carries no counts
}

TEST(CanError, BytesPastTheFrameLengthReadAsUnspecified) {
  CanFrame frame = error_frame(0x204, {0, 0x01});
  frame.data[6] = 0x80;  // beyond len 2: not part of the frame
  const std::optional<CanErrorReport> report = decode_error_frame(frame);
  ASSERT_TRUE(report.has_value());
  EXPECT_TRUE(report->controller_rx_overflow);
  EXPECT_TRUE(report->has_error_counts);
  EXPECT_EQ(report->tx_error_count, 0);
}

TEST(CanError, ForEachCounterNamesEveryField) {
  CanErrorCounters c;
  c.error_frames = 1;
  c.bus_off = 2;
  c.controller_rx_overflow = 3;
  c.controller_tx_overflow = 4;
  c.error_passive = 5;
  c.error_warning = 6;
  c.back_to_error_active = 7;
  c.restarted = 8;
  c.lost_arbitration = 9;
  c.protocol = 10;
  c.transceiver = 11;
  c.no_ack = 12;
  c.bus_error = 13;
  c.tx_timeout = 14;
  c.unknown_class = 15;
  c.last_tx_error_count = 16;
  c.last_rx_error_count = 17;

  std::vector<std::pair<std::string, std::uint64_t>> seen;
  c.for_each_counter(
      [&seen](const char* name, std::uint64_t value) { seen.emplace_back(name, value); });
  const std::vector<std::pair<std::string, std::uint64_t>> expected{{"error_frames", 1},
                                                                    {"bus_off", 2},
                                                                    {"controller_rx_overflow", 3},
                                                                    {"controller_tx_overflow", 4},
                                                                    {"error_passive", 5},
                                                                    {"error_warning", 6},
                                                                    {"back_to_error_active", 7},
                                                                    {"restarted", 8},
                                                                    {"lost_arbitration", 9},
                                                                    {"protocol", 10},
                                                                    {"transceiver", 11},
                                                                    {"no_ack", 12},
                                                                    {"bus_error", 13},
                                                                    {"tx_timeout", 14},
                                                                    {"unknown_class", 15},
                                                                    {"last_tx_error_count", 16},
                                                                    {"last_rx_error_count", 17}};
  EXPECT_EQ(seen, expected);
  // A field added without a line in for_each_counter changes the size first.
  EXPECT_EQ(sizeof(CanErrorCounters), expected.size() * sizeof(std::uint64_t));
}

}  // namespace
}  // namespace lrodom::drivers::can
