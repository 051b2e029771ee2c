#pragma once
// Where a CAN driver thread's frames come from: a live SocketCAN socket or a candump log being
// replayed. Both hand out batches of frames through one interface, so the thread (and its tests)
// does not care which.

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "drivers/can/can_frame.hpp"
#include "drivers/capture/candump_reader.hpp"
#include "drivers/io/replay_pacer.hpp"
#include "drivers/io/socketcan_source.hpp"

namespace lrodom::drivers::io {

enum class CanSourceStatus : std::uint8_t {
  kFrames,  // count frames (possibly 0)
  kIdle,    // nothing within the timeout, or the interface is down and being reopened
  kEnd,     // a replay reached the end of its log (or failed reading it: see the counters)
};

static_assert(can::kMaxBuses <= 8, "CanSourceRead::drained has a bit per bus");

struct CanSourceRead {
  CanSourceStatus status = CanSourceStatus::kIdle;
  int count = 0;
  // Bit b: nothing more was waiting on bus b after this read (CanReceiveResult::drained), so
  // whatever it sends next comes after now. Live, a stream's watermark follows the clock only
  // over a drained bus: frames of two buses are not read in time order.
  std::uint8_t drained = 0;
};

// The source's own counters, copied into the driver's statistics.
struct CanSourceCounters {
  // Live: each bus's socket, by CanFrame::bus.
  std::array<std::optional<SocketCanCounters>, can::kMaxBuses> sockets;
  std::uint64_t wait_errors = 0;  // live, several buses: poll failed (each waits the timeout out)
  std::optional<capture::CandumpStats> replay;  // replay
  bool replay_failed = false;                 // the log could not be read to its end
};

class CanFrameSource {
 public:
  virtual ~CanFrameSource() = default;
  // Fills the front of `out`, waiting at most about timeout_ms. Never allocates.
  virtual CanSourceRead read(std::span<can::CanFrame> out, int timeout_ms) noexcept = 0;
  virtual void copy_counters(CanSourceCounters& out) const noexcept = 0;
};

// Live: one SocketCAN socket per bus, each stamping its frames with its own CanFrame::bus. With
// several it waits on all of them at once, reads the ready ones starting from a different bus
// each time (so a busy bus cannot starve a quiet one), and gives a bus whose interface is down a
// reopen attempt at every read, on its own backoff, without holding up the others.
class SocketCanFrameSource final : public CanFrameSource {
 public:
  explicit SocketCanFrameSource(SocketCanSource source);
  // Throws std::invalid_argument for no source, more than can::kMaxBuses, or two on one bus.
  explicit SocketCanFrameSource(std::vector<SocketCanSource> sources);
  CanSourceRead read(std::span<can::CanFrame> out, int timeout_ms) noexcept override;
  void copy_counters(CanSourceCounters& out) const noexcept override;

 private:
  CanSourceRead read_one(std::span<can::CanFrame> out, int timeout_ms) noexcept;
  CanSourceRead read_several(std::span<can::CanFrame> out, int timeout_ms) noexcept;

  std::vector<SocketCanSource> sources_;
  std::size_t first_ = 0;  // the bus read first next time
  std::uint64_t wait_errors_ = 0;
};

// Replays a candump log. speed 0 delivers frames as fast as they are read; speed 1 paces them as
// they were recorded (the first frame at once), 2 twice as fast, and so on. Frames keep the
// log's own times either way. After a stall (back-pressure from a full ring, a descheduled
// thread) pacing resumes from the late frame rather than bursting to catch up.
class CandumpFrameSource final : public CanFrameSource {
 public:
  // Throws std::invalid_argument without a reader or for a speed not 0 or in [0.01, 1000].
  // stamp_on_delivery: each frame gets the host time it is handed over, as a live SocketCAN
  // bus stamps it (a log played as a live bus, for tests); otherwise it keeps the log's time.
  // `clock`: the run's replay clock, shared with its pcap (replay_pacer.hpp); null: its own.
  CandumpFrameSource(std::unique_ptr<capture::CandumpReader> reader, double speed,
                     bool stamp_on_delivery = false, std::shared_ptr<ReplayClock> clock = nullptr);
  CanSourceRead read(std::span<can::CanFrame> out, int timeout_ms) noexcept override;
  void copy_counters(CanSourceCounters& out) const noexcept override;

 private:
  std::unique_ptr<capture::CandumpReader> reader_;
  ReplayPacer pacer_;
  bool stamp_on_delivery_;
  std::optional<can::CanFrame> held_;  // read but not yet due
  bool ended_ = false;
  bool failed_ = false;
};

}  // namespace lrodom::drivers::io
