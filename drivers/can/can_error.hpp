#pragma once
// SocketCAN error frames (linux/can/error.h): what the controller, the transceiver or the driver
// reported, decoded into plain fields, and counters of each kind for the statistics. The layout
// is the kernel's: the error class bits in the id, the details in data[0..7].

#include <cstdint>
#include <optional>

#include "drivers/can/can_frame.hpp"

namespace lrodom::drivers::can {

// Error class bits: CanFrame::id of an error frame (CAN_ERR_FLAG already removed).
enum CanErrorClass : std::uint32_t {
  kErrorTxTimeout = 0x001,        // the driver gave up on a transmission
  kErrorLostArbitration = 0x002,  // data[0]: bit position, 0 if unknown
  kErrorController = 0x004,       // data[1]: CanControllerStatus bits
  kErrorProtocol = 0x008,         // data[2]: violation type bits, data[3]: location in the frame
  kErrorTransceiver = 0x010,      // data[4]: wiring fault (CANH/CANL open or shorted)
  kErrorNoAck = 0x020,            // nobody acknowledged a transmitted frame
  kErrorBusOff = 0x040,           // the controller left the bus (TX error counter over 255)
  kErrorBusError = 0x080,         // any bus error; one per faulty frame, so it may flood
  kErrorRestarted = 0x100,        // the controller came back after bus-off
  kErrorCounters = 0x200,         // data[6]: TX error counter, data[7]: RX error counter
};
// Every class above: the error mask that subscribes to all of them.
inline constexpr std::uint32_t kAllErrorClasses = 0x3FF;

// Controller status bits: data[1] of a kErrorController frame.
enum CanControllerStatus : std::uint8_t {
  kControllerRxOverflow = 0x01,  // the controller's receive buffer overflowed: frames were lost
  kControllerTxOverflow = 0x02,
  kControllerRxWarning = 0x04,  // an error counter reached the warning level (96)
  kControllerTxWarning = 0x08,
  kControllerRxPassive = 0x10,  // an error counter exceeded 127: error passive
  kControllerTxPassive = 0x20,
  kControllerActive = 0x40,  // back to error active
};

// One error frame, decoded. A class without detail bytes (or with the detail 0, "unspecified")
// still sets its flag.
struct CanErrorReport {
  bool tx_timeout = false;
  bool lost_arbitration = false;
  std::uint8_t lost_arbitration_bit = 0;  // position in the bit stream; 0: unspecified
  bool controller = false;                // a controller problem; the fields below say which
  bool controller_rx_overflow = false;
  bool controller_tx_overflow = false;
  bool rx_warning = false;
  bool tx_warning = false;
  bool rx_passive = false;
  bool tx_passive = false;
  bool back_to_error_active = false;
  bool protocol = false;
  std::uint8_t protocol_type = 0;  // CAN_ERR_PROT_* bits (bit, form, stuff, ...); 0: unspecified
  std::uint8_t protocol_location = 0;  // CAN_ERR_PROT_LOC_* code; 0: unspecified
  bool transceiver = false;
  std::uint8_t transceiver_status = 0;  // CAN_ERR_TRX_* code; 0: unspecified
  bool no_ack = false;
  bool bus_off = false;
  bool bus_error = false;
  bool restarted = false;
  // Drivers fill data[6..7] reliably only when they set kErrorCounters, so the counts are taken
  // from such frames alone.
  bool has_error_counts = false;
  std::uint8_t tx_error_count = 0;
  std::uint8_t rx_error_count = 0;
  std::uint32_t unknown_classes = 0;  // class bits newer than this decoder
};

// Decodes an error frame; nullopt for a frame without kError. Detail bytes past frame.len read
// as 0 (unspecified): the kernel always sends 8, a short frame comes only from a broken source.
std::optional<CanErrorReport> decode_error_frame(const CanFrame& frame) noexcept;

// How often each kind of error was reported, for the statistics. Owned by one thread.
struct CanErrorCounters {
  std::uint64_t error_frames = 0;
  std::uint64_t bus_off = 0;
  std::uint64_t controller_rx_overflow = 0;
  std::uint64_t controller_tx_overflow = 0;
  std::uint64_t error_passive = 0;  // frames reporting RX or TX error passive
  std::uint64_t error_warning = 0;  // frames reporting an RX or TX warning
  std::uint64_t back_to_error_active = 0;
  std::uint64_t restarted = 0;
  std::uint64_t lost_arbitration = 0;
  std::uint64_t protocol = 0;
  std::uint64_t transceiver = 0;
  std::uint64_t no_ack = 0;
  std::uint64_t bus_error = 0;
  std::uint64_t tx_timeout = 0;
  std::uint64_t unknown_class = 0;  // frames with a class bit this decoder does not know
  // Levels, not counts: the error counters of the latest frame that carried them.
  std::uint64_t last_tx_error_count = 0;
  std::uint64_t last_rx_error_count = 0;

  void count(const CanErrorReport& report) noexcept;

  // Calls visit(name, value) for every field above, in declaration order; name is a string
  // literal, so a publisher can keep the pointer.
  template <typename Visit>
  void for_each_counter(Visit&& visit) const {
    visit("error_frames", error_frames);
    visit("bus_off", bus_off);
    visit("controller_rx_overflow", controller_rx_overflow);
    visit("controller_tx_overflow", controller_tx_overflow);
    visit("error_passive", error_passive);
    visit("error_warning", error_warning);
    visit("back_to_error_active", back_to_error_active);
    visit("restarted", restarted);
    visit("lost_arbitration", lost_arbitration);
    visit("protocol", protocol);
    visit("transceiver", transceiver);
    visit("no_ack", no_ack);
    visit("bus_error", bus_error);
    visit("tx_timeout", tx_timeout);
    visit("unknown_class", unknown_class);
    visit("last_tx_error_count", last_tx_error_count);
    visit("last_rx_error_count", last_rx_error_count);
  }
};

}  // namespace lrodom::drivers::can
