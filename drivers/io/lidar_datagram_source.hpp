#pragma once
// Where a LiDAR driver thread's datagrams come from: the sensor's UDP data and position ports
// live, or a pcap being replayed. Both hand out batches through one interface, so the thread
// (and its tests) does not care which, as the CAN thread's CanFrameSource does for CAN.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "drivers/capture/capture_stats.hpp"
#include "drivers/capture/pcap_udp_reader.hpp"
#include "drivers/io/replay_pacer.hpp"
#include "drivers/io/udp_socket_source.hpp"

namespace lrodom::drivers::io {

enum class LidarPort : std::uint8_t { kData, kPosition };

enum class LidarSourceStatus : std::uint8_t {
  kDatagrams,  // count datagrams (possibly 0)
  kIdle,       // nothing within the timeout, or a failing socket waited out (counted)
  kEnd,        // a replay reached the end of its capture (or failed reading it: the counters)
};

struct LidarSourceRead {
  LidarSourceStatus status = LidarSourceStatus::kIdle;
  int count = 0;
};

// The source's own counters, copied into the driver's statistics.
struct LidarSourceCounters {
  UdpSourceCounters data_socket;      // live
  UdpSourceCounters position_socket;  // live, with a position port
  // poll() or a socket read failed (not a timeout, not a signal): the source waited one
  // timeout before returning, so a broken socket costs no CPU.
  std::uint64_t wait_errors = 0;
  std::optional<capture::CaptureStats> replay;  // replay
  bool replay_failed = false;                   // the capture could not be read to its end
};

class LidarDatagramSource {
 public:
  virtual ~LidarDatagramSource() = default;
  // Fills the fronts of `out` and `ports` (of equal size) with datagrams and the port each came
  // to, waiting at most about timeout_ms. Never allocates.
  virtual LidarSourceRead read(std::span<ReceivedDatagram> out, std::span<LidarPort> ports,
                               int timeout_ms) noexcept = 0;
  virtual void copy_counters(LidarSourceCounters& out) const noexcept = 0;
};

// The live sensor: its data socket and, optionally, its position socket.
class UdpLidarSource final : public LidarDatagramSource {
 public:
  UdpLidarSource(UdpSocketSource data, std::optional<UdpSocketSource> position)
      : data_(std::move(data)), position_(std::move(position)) {}
  LidarSourceRead read(std::span<ReceivedDatagram> out, std::span<LidarPort> ports,
                       int timeout_ms) noexcept override;
  void copy_counters(LidarSourceCounters& out) const noexcept override;
  std::uint16_t data_port() const noexcept { return data_.info().local_port; }

 private:
  UdpSocketSource data_;
  std::optional<UdpSocketSource> position_;
  std::uint64_t wait_errors_ = 0;
};

// Replays a pcap's datagrams to the data port (and the position port, if any) with their
// capture times as receive times, paced by ReplayPacer (speed 0: as fast as they are read).
class PcapLidarSource final : public LidarDatagramSource {
 public:
  // Throws std::invalid_argument without a reader or for a bad speed. The reader must filter
  // on the two ports. `clock`: the run's replay clock, shared with its CAN log; null: its own.
  PcapLidarSource(std::unique_ptr<capture::PcapUdpReader> reader, std::uint16_t data_port,
                  double speed, std::shared_ptr<ReplayClock> clock = nullptr);
  LidarSourceRead read(std::span<ReceivedDatagram> out, std::span<LidarPort> ports,
                       int timeout_ms) noexcept override;
  void copy_counters(LidarSourceCounters& out) const noexcept override;

 private:
  std::unique_ptr<capture::PcapUdpReader> reader_;
  std::uint16_t data_port_;
  ReplayPacer pacer_;
  // Read but not yet due; the reader's payload stays valid until its next call.
  std::optional<capture::CapturedDatagram> held_;
  bool ended_ = false;
  bool failed_ = false;
};

}  // namespace lrodom::drivers::io
