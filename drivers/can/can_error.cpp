#include "drivers/can/can_error.hpp"

#include <cstddef>

namespace lrodom::drivers::can {
namespace {

std::uint8_t data_byte(const CanFrame& frame, std::size_t index) noexcept {
  return index < frame.len ? frame.data[index] : 0;
}

bool has(std::uint32_t bits, std::uint32_t flag) noexcept { return (bits & flag) != 0; }

}  // namespace

std::optional<CanErrorReport> decode_error_frame(const CanFrame& frame) noexcept {
  if (!frame.error()) return std::nullopt;
  const std::uint32_t classes = frame.id;
  CanErrorReport report;
  report.tx_timeout = has(classes, kErrorTxTimeout);
  report.lost_arbitration = has(classes, kErrorLostArbitration);
  if (report.lost_arbitration) report.lost_arbitration_bit = data_byte(frame, 0);
  report.controller = has(classes, kErrorController);
  if (report.controller) {
    const std::uint8_t status = data_byte(frame, 1);
    report.controller_rx_overflow = has(status, kControllerRxOverflow);
    report.controller_tx_overflow = has(status, kControllerTxOverflow);
    report.rx_warning = has(status, kControllerRxWarning);
    report.tx_warning = has(status, kControllerTxWarning);
    report.rx_passive = has(status, kControllerRxPassive);
    report.tx_passive = has(status, kControllerTxPassive);
    report.back_to_error_active = has(status, kControllerActive);
  }
  report.protocol = has(classes, kErrorProtocol);
  if (report.protocol) {
    report.protocol_type = data_byte(frame, 2);
    report.protocol_location = data_byte(frame, 3);
  }
  report.transceiver = has(classes, kErrorTransceiver);
  if (report.transceiver) report.transceiver_status = data_byte(frame, 4);
  report.no_ack = has(classes, kErrorNoAck);
  report.bus_off = has(classes, kErrorBusOff);
  report.bus_error = has(classes, kErrorBusError);
  report.restarted = has(classes, kErrorRestarted);
  report.has_error_counts = has(classes, kErrorCounters);
  if (report.has_error_counts) {
    report.tx_error_count = data_byte(frame, 6);
    report.rx_error_count = data_byte(frame, 7);
  }
  report.unknown_classes = classes & ~kAllErrorClasses;
  return report;
}

void CanErrorCounters::count(const CanErrorReport& r) noexcept {
  const auto add = [](std::uint64_t& counter, bool happened) { counter += happened ? 1 : 0; };
  ++error_frames;
  add(bus_off, r.bus_off);
  add(controller_rx_overflow, r.controller_rx_overflow);
  add(controller_tx_overflow, r.controller_tx_overflow);
  add(error_passive, r.rx_passive || r.tx_passive);
  add(error_warning, r.rx_warning || r.tx_warning);
  add(back_to_error_active, r.back_to_error_active);
  add(restarted, r.restarted);
  add(lost_arbitration, r.lost_arbitration);
  add(protocol, r.protocol);
  add(transceiver, r.transceiver);
  add(no_ack, r.no_ack);
  add(bus_error, r.bus_error);
  add(tx_timeout, r.tx_timeout);
  add(unknown_class, r.unknown_classes != 0);
  if (r.has_error_counts) {
    last_tx_error_count = r.tx_error_count;
    last_rx_error_count = r.rx_error_count;
  }
}

}  // namespace lrodom::drivers::can
