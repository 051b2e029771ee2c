#pragma once
// Live UDP input: one bound IPv4 socket, read in batches with recvmmsg, each datagram stamped with
// the kernel's receive time. Opening allocates and may fail with a message; receiving allocates
// nothing, never throws and reports through a status and counters.
//
// A source is owned and read by one thread (the driver thread); its counters are plain fields,
// which that thread copies out for whoever publishes statistics.

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/common/time.hpp"
#include "drivers/io/owned_fd.hpp"

namespace lrodom::drivers::io {

// Largest datagram kept whole (a Velodyne data packet is 1206 bytes). A longer one is cut to this
// size and flagged truncated.
inline constexpr std::size_t kMaxDatagramBytes = 2048;
// Most datagrams one receive_batch call returns: the number of preallocated recvmmsg headers.
inline constexpr std::size_t kMaxBatch = 64;

struct UdpSourceConfig {
  // Local IPv4 address to bind. 0.0.0.0 also receives broadcast (Velodyne sends to
  // 255.255.255.255 by default) and multicast.
  std::string bind_address = "0.0.0.0";
  // 0 lets the kernel pick a free port (tests); UdpSocketInfo::local_port says which.
  std::uint16_t port = 0;
  // Empty: no group. Otherwise an IPv4 multicast address, joined with IP_ADD_MEMBERSHIP.
  std::string multicast_group;
  // Local address of the interface the group is joined on; 0.0.0.0 lets the kernel choose by
  // its routing table.
  std::string multicast_interface_address = "0.0.0.0";
  // SO_RCVBUF request; 0 keeps the kernel default. 4 MiB holds about a second of VLP-16 data
  // (754 packets/s), so a stalled reader loses nothing for that long.
  int receive_buffer_bytes = 4 * 1024 * 1024;
  // SO_REUSEADDR: a second reader (a debugging tool) may bind the same port; broadcast and
  // multicast datagrams reach both, but a unicast datagram reaches only the last one bound, so
  // the daemon leaves it off and a tool that wants to listen alongside turns it on.
  bool reuse_address = false;
};

// What the socket really got, read back from the kernel after opening.
struct UdpSocketInfo {
  std::uint16_t local_port = 0;            // as bound; resolves a configured port 0
  int requested_receive_buffer_bytes = 0;  // from the config; 0 for an adopted fd
  // SO_RCVBUF read back. Linux stores twice the request (the extra half pays for its own
  // bookkeeping) after capping the request at net.core.rmem_max, unless SO_RCVBUFFORCE set it.
  int effective_receive_buffer_bytes = 0;
  bool receive_buffer_forced = false;  // SO_RCVBUF was capped and SO_RCVBUFFORCE obtained it
  // The request is not fully honoured (effective < twice the request): raise net.core.rmem_max
  // or grant CAP_NET_ADMIN.
  bool receive_buffer_clamped = false;
};

struct ReceivedDatagram {
  // Kernel receive time, or the time receive_batch read it when kernel_timestamp is false.
  core::TimeNs receive_time_ns = 0;
  std::uint16_t length = 0;          // bytes stored in payload
  bool truncated = false;            // longer than payload; the rest is lost (MSG_TRUNC)
  bool kernel_timestamp = false;     // receive_time_ns came from SCM_TIMESTAMPNS
  std::uint32_t source_address = 0;  // IPv4, host byte order; 0 when the peer is not AF_INET
  std::uint16_t source_port = 0;     // host byte order
  std::array<std::uint8_t, kMaxDatagramBytes> payload{};

  std::span<const std::uint8_t> bytes() const noexcept { return {payload.data(), length}; }
};

enum class ReceiveStatus : std::uint8_t {
  kOk,           // count datagrams written; 0 after a spurious wake-up
  kTimeout,      // nothing arrived within timeout_ms
  kInterrupted,  // a signal ended the wait (EINTR); check for a stop request, then call again
  kError,        // error_number says why
};

std::string_view to_string(ReceiveStatus status) noexcept;

struct ReceiveResult {
  ReceiveStatus status = ReceiveStatus::kOk;
  int count = 0;         // datagrams written to the front of out
  int error_number = 0;  // errno, for kError
};

struct UdpSourceCounters {
  std::uint64_t datagrams = 0;
  std::uint64_t batches = 0;  // recvmmsg calls that returned at least one datagram
  std::uint64_t truncated = 0;
  // Datagrams the kernel dropped because the receive buffer was full (SO_RXQ_OVFL): the count
  // the last datagram read carried, i.e. the drops before it was queued.
  std::uint64_t kernel_dropped = 0;
  std::uint64_t without_kernel_timestamp = 0;  // stamped with CLOCK_REALTIME at read time instead
  std::uint64_t timeouts = 0;
  std::uint64_t interrupted = 0;
  std::uint64_t spurious_wakeups = 0;  // poll said readable, recvmmsg found nothing
  // Receive errors by errno class.
  std::uint64_t errors_out_of_memory = 0;  // ENOMEM, ENOBUFS: the kernel is short of memory
  std::uint64_t errors_bad_socket = 0;     // EBADF, ENOTSOCK, EINVAL, EFAULT: not a usable socket
  std::uint64_t errors_other = 0;
};

struct UdpOpenResult;

class UdpSocketSource {
 public:
  // Creates, configures and binds a socket. On failure the result holds no source and an error
  // naming the endpoint and the step, e.g. "udp 0.0.0.0:2368: bind failed: Address already in
  // use".
  static UdpOpenResult open(const UdpSourceConfig& config);

  // Adopts fd, any datagram socket (tests pass one end of a socketpair), exactly as configured:
  // no option is set, so receive times come from the kernel only if the caller enabled
  // SO_TIMESTAMPNS. The source closes fd.
  explicit UdpSocketSource(int fd);

  UdpSocketSource(UdpSocketSource&& other) noexcept;
  UdpSocketSource& operator=(UdpSocketSource&& other) noexcept;
  UdpSocketSource(const UdpSocketSource&) = delete;
  UdpSocketSource& operator=(const UdpSocketSource&) = delete;
  ~UdpSocketSource();

  // Waits up to timeout_ms (0: do not wait, -1: forever) for the socket to become readable, then
  // takes every queued datagram up to min(out.size(), kMaxBatch) in one recvmmsg. A caller that
  // loops until a stop flag is set thus sees the flag within about timeout_ms.
  ReceiveResult receive_batch(std::span<ReceivedDatagram> out, int timeout_ms) noexcept;

  int fd() const noexcept { return fd_.get(); }  // for a caller that polls several sources
  const UdpSocketInfo& info() const noexcept { return info_; }
  const UdpSourceCounters& counters() const noexcept { return counters_; }

 private:
  struct Scratch;  // recvmmsg headers and their buffers, allocated once

  UdpSocketSource(int fd, const UdpSocketInfo& info);
  ReceiveResult fail(int error_number) noexcept;

  OwnedFd fd_;
  UdpSocketInfo info_;
  UdpSourceCounters counters_;
  std::unique_ptr<Scratch> scratch_;
};

struct UdpOpenResult {
  std::optional<UdpSocketSource> source;  // engaged on success
  std::string error;                      // empty on success
};

}  // namespace lrodom::drivers::io
