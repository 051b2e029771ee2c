#pragma once
// Several CAN nodes sharing one bus. Each node sends its own frames in the order it queued them
// (one transmit FIFO per node, as the radar and the IMU send their lists); whenever the bus falls
// idle, the head frames of every node that has one ready take part in arbitration and the lowest
// arbitration key goes first (can_arbitration_key). So the IMU's low ids slip in between the
// frames of a long radar list, and a frame waits while the bus is busy: bus load and frame
// interleaving come out as on the real bus.
//
// Streaming: the caller queues frames as its sensors produce them and asks for the frames whose
// transmission starts no later than a horizon, the earliest instant at which any node may still
// queue a new frame. Frames starting before that are final, since no later frame can take part
// in their arbitration.

#include <cstddef>
#include <deque>
#include <functional>
#include <vector>

#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"
#include "tools/sim/wire/can_bus_clock.hpp"

namespace lrodom::sim {

class CanBusArbiter {
 public:
  // Receives each frame as it is received on the bus, time_ns its receive time (end of frame).
  using FrameSink = std::function<void(const drivers::can::CanFrame&)>;

  // Throws std::invalid_argument for no nodes or a bit rate of 0.
  CanBusArbiter(std::size_t nodes, std::uint32_t bit_rate_bps, FrameSink sink);

  // Queues `frame` on `node`, ready to be sent from `ready`. A node's frames must be queued with
  // non-decreasing ready times.
  void queue(std::size_t node, core::TimeNs ready, const drivers::can::CanFrame& frame);

  // Sends every frame whose transmission starts at or before `horizon`.
  void send_until(core::TimeNs horizon);
  // Sends everything queued.
  void flush() { send_until(INT64_MAX); }

  std::size_t queued() const noexcept;
  // The longest any frame waited from ready to the start of its transmission.
  core::TimeNs max_wait_ns() const noexcept { return max_wait_ns_; }
  std::uint64_t frames_sent() const noexcept { return frames_sent_; }
  // Bits sent, stuff bits and intermission included: bits / bit rate / time is the bus load.
  std::uint64_t bits_sent() const noexcept { return bits_sent_; }

 private:
  struct Pending {
    core::TimeNs ready;
    drivers::can::CanFrame frame;
  };

  CanBusClock clock_;
  FrameSink sink_;
  std::vector<std::deque<Pending>> nodes_;
  core::TimeNs max_wait_ns_ = 0;
  std::uint64_t frames_sent_ = 0;
  std::uint64_t bits_sent_ = 0;
};

}  // namespace lrodom::sim
