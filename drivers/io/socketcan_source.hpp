#pragma once
// Live CAN input: one CAN_RAW socket bound to one interface, CAN FD enabled, read in batches with
// recvmmsg and turned into can::CanFrame values stamped with the kernel's receive time. Error
// frames reach the caller like any other frame, flagged can::kError and laid out as a candump log
// gives them (id: the class bits without CAN_ERR_FLAG; len and data as received), so that the one
// who dispatches frames counts a live bus's errors and a replayed one's in the same place.
// Opening allocates and may fail with a message; receiving allocates nothing, never throws and
// reports through a status and counters.
//
// Losing the interface is expected on a vehicle (a USB adapter unplugged, `ip link set can0
// down` to change the bit rate), so the source reopens it by name on its own:
//   ENETDOWN  the interface went down. The socket stays bound and would receive again once it is
//             up, but it could not tell that from an interface deleted and made again under the
//             same name (deleting takes it down first), so it is reopened by name all the same;
//   ENODEV    the interface was unregistered; the kernel unbound the socket, which will never
//             receive again;
//   ENXIO     the kernel's answer for a vanished device on the send path; treated alike should a
//             driver return it on receive.
// On any of them the source closes the socket and retries open after 100 ms, doubling the delay
// up to 5 s (config). Reopening succeeds only once the interface exists and is up. Meanwhile
// receive_batch sleeps at most its timeout and reports kInterfaceDown.
//
// A source is owned and read by one thread (the CAN driver thread); its counters are plain
// fields, which that thread copies out for whoever publishes statistics.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/time.hpp"
#include "drivers/can/can_error.hpp"
#include "drivers/can/can_frame.hpp"
#include "drivers/io/owned_fd.hpp"
#include "drivers/io/reopen_backoff.hpp"

namespace lrodom::drivers::io {

// Most frames one receive_batch call reads: the number of preallocated recvmmsg headers.
inline constexpr std::size_t kMaxCanBatch = 64;
// The kernel's limit on CAN_RAW_FILTER entries (CAN_RAW_FILTER_MAX).
inline constexpr std::size_t kMaxCanFilters = 512;

// Accepts frames whose id matches `id` in the bits set in `mask`, in one frame format: a
// standard-id filter never passes an extended frame and vice versa. Data and remote frames pass
// alike. Example: {0x300, 0x700} takes 0x300..0x3FF; {id, can::kStandardIdMask} takes one id.
struct SocketCanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool extended = false;  // 29-bit ids; id and mask then use up to 29 bits, else 11
};

struct SocketCanSourceConfig {
  std::string interface_name = "can0";
  std::uint8_t bus = 0;  // written to CanFrame::bus of every frame
  // Empty: every frame. Otherwise a frame passes if any filter accepts it; the kernel drops the
  // rest before they cost a socket buffer.
  std::vector<SocketCanFilter> filters;
  // can::CanErrorClass bits to receive as error frames; 0 receives none. kErrorBusError comes
  // once per faulty frame on a bad bus: drop it here if that load matters.
  std::uint32_t error_classes = can::kAllErrorClasses;
  // SO_RCVBUF request; 0 keeps the kernel default. The kernel charges each queued frame its
  // whole buffer (several hundred bytes), so 4 MiB hold half a second or more of a fully loaded
  // 1 Mbit/s bus (some 9000 frames/s).
  int receive_buffer_bytes = 4 * 1024 * 1024;
  // Delays between reopen attempts after the interface went away (see the top of this file).
  int reopen_initial_delay_ms = 100;
  int reopen_max_delay_ms = 5000;
};

// What the socket really got, read back from the kernel after opening.
struct SocketCanInfo {
  int interface_index = 0;                 // 0 for an adopted fd
  int requested_receive_buffer_bytes = 0;  // from the config; 0 for an adopted fd
  // SO_RCVBUF read back; Linux stores twice the request, capped at net.core.rmem_max unless
  // SO_RCVBUFFORCE (CAP_NET_ADMIN) set it.
  int effective_receive_buffer_bytes = 0;
  bool receive_buffer_forced = false;
  bool receive_buffer_clamped = false;  // effective < twice the request
};

// The step of opening a CAN socket that failed.
enum class CanOpenStep : std::uint8_t {
  kNone,  // success
  kSocket,
  kInterfaceIndex,  // SIOCGIFINDEX: usually ENODEV, no interface of that name
  kFdFrames,
  kFilter,
  kErrorFilter,
  kTimestamps,
  kDropCounter,
  kReceiveBuffer,
  kBind,
  kInterfaceFlags,  // SIOCGIFFLAGS
  kInterfaceDown,   // the interface exists but is down (error_number is ENETDOWN)
};

// "socket(AF_CAN)", "bind", ...: how open-failure messages name the step.
std::string_view to_string(CanOpenStep step) noexcept;

// One attempt to open a CAN socket, reported without allocating, so that reopening on the
// receive path allocates nothing either.
struct CanSocketAttempt {
  int fd = -1;  // the open socket on success, owned by whoever receives the attempt
  CanOpenStep failed_step = CanOpenStep::kNone;
  int error_number = 0;
  SocketCanInfo info;
};

// "can0: socket(AF_CAN) failed: Address family not supported by protocol", or "can0: interface
// is down". Allocates.
std::string describe_open_failure(std::string_view interface_name, const CanSocketAttempt& attempt);

// Opens a socket for a source; the source closes the fd it returns. SocketCanSource::open uses the
// real CAN socket; tests hand out socketpair ends or failures.
using CanSocketOpener = std::function<CanSocketAttempt()>;

enum class CanReceiveStatus : std::uint8_t {
  kOk,             // count frames written; may be 0 (a spurious wake-up, or only skipped ones)
  kTimeout,        // nothing arrived within timeout_ms
  kInterrupted,    // a signal ended the wait (EINTR); check for a stop request, then call again
  kInterfaceDown,  // no socket: the interface is gone or down, and reopening has not succeeded
  kError,          // error_number says why
};

std::string_view to_string(CanReceiveStatus status) noexcept;

struct CanReceiveResult {
  CanReceiveStatus status = CanReceiveStatus::kOk;
  int count = 0;         // frames written to the front of out
  int error_number = 0;  // errno for kError; for kInterfaceDown the one that closed the socket
  // Nothing more was waiting: the queue was read to its end, nothing came within the timeout, or
  // the interface is down. A frame still to come arrives after this read.
  bool drained = false;
};

struct SocketCanCounters {
  std::uint64_t frames = 0;  // delivered to the caller: data, remote and error frames
  std::uint64_t fd_frames = 0;
  std::uint64_t error_frames = 0;  // of frames, the error frames (decoding them is the caller's)
  // recvmmsg calls that read at least one message, whether or not it became a frame.
  std::uint64_t batches = 0;
  // Read neither as a struct can_frame (16 bytes) nor as a struct canfd_frame (72 bytes), or
  // longer than the latter, or an error frame in the CAN FD layout (the kernel sends none);
  // skipped.
  std::uint64_t wrong_size = 0;
  std::uint64_t bad_length = 0;                // len over 8 (classic) or 64 (FD); skipped
  std::uint64_t without_kernel_timestamp = 0;  // stamped with CLOCK_REALTIME at read time instead
  // Frames the kernel dropped because the receive buffer was full (SO_RXQ_OVFL), summed over
  // every socket this source opened; known once a frame queued after the drops is read.
  std::uint64_t kernel_dropped = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t interrupted = 0;
  std::uint64_t spurious_wakeups = 0;  // poll said readable, recvmmsg found nothing
  // Receive errors that closed the socket, by errno.
  std::uint64_t closed_on_enetdown = 0;
  std::uint64_t closed_on_enodev = 0;
  std::uint64_t closed_on_enxio = 0;
  std::uint64_t reopen_attempts = 0;
  std::uint64_t reopens = 0;  // attempts that succeeded
  // Other receive errors, by errno class; the socket stays open.
  std::uint64_t errors_out_of_memory = 0;  // ENOMEM, ENOBUFS
  std::uint64_t errors_bad_socket = 0;     // EBADF, ENOTSOCK, EINVAL, EFAULT
  std::uint64_t errors_other = 0;
};

struct SocketCanOpenResult;

class SocketCanSource {
 public:
  // Checks the config, then opens, configures and binds a CAN_RAW socket: CAN FD frames on,
  // the filters, the error classes, SO_TIMESTAMPNS, SO_RXQ_OVFL, SO_RCVBUF. On failure the result
  // holds no source and an error naming the interface and the step, e.g. "can0: socket(AF_CAN)
  // failed: Address family not supported by protocol".
  static SocketCanOpenResult open(const SocketCanSourceConfig& config);

  // Adopts fd (tests pass one end of a socketpair carrying kernel-layout frames; -1 starts with
  // the interface down) exactly as configured: no option is set, so receive times come from the
  // kernel only if the caller enabled SO_TIMESTAMPNS. After ENETDOWN, ENODEV or ENXIO the source
  // reopens with `opener`, or when it is empty with a real socket built from `config`. The source
  // closes every fd it holds.
  SocketCanSource(int fd, SocketCanSourceConfig config, CanSocketOpener opener = {});

  SocketCanSource(SocketCanSource&& other) noexcept;
  SocketCanSource& operator=(SocketCanSource&& other) noexcept;
  SocketCanSource(const SocketCanSource&) = delete;
  SocketCanSource& operator=(const SocketCanSource&) = delete;
  ~SocketCanSource();

  // Waits up to timeout_ms (0: do not wait, -1: forever) for frames, then takes every queued one
  // up to min(out.size(), kMaxCanBatch) in one recvmmsg and writes the frames (data, remote and
  // error frames) to the front of out. While the interface is down it sleeps until the next reopen attempt or the
  // timeout, whichever comes first, and after a successful reopen waits for frames for the rest
  // of the timeout; so it never blocks much longer than timeout_ms (an attempt's own system
  // calls aside), and a caller that loops until a stop flag is set sees the flag in time.
  CanReceiveResult receive_batch(std::span<can::CanFrame> out, int timeout_ms) noexcept;

  int fd() const noexcept { return fd_.get(); }  // -1 while the interface is down
  bool interface_down() const noexcept { return !fd_.valid(); }
  const SocketCanInfo& info() const noexcept { return info_; }
  const SocketCanSourceConfig& config() const noexcept { return config_; }
  const SocketCanCounters& counters() const noexcept { return counters_; }
  // The latest failed reopen attempt (failed_step kNone if none failed); describe_open_failure
  // turns it into a message for the log.
  const CanSocketAttempt& last_reopen_failure() const noexcept { return last_reopen_failure_; }

 private:
  struct Scratch;  // recvmmsg headers and their buffers, allocated once

  SocketCanSource(int fd, SocketCanSourceConfig config, CanSocketOpener opener,
                  const SocketCanInfo& info);
  CanReceiveResult go_down(int error_number) noexcept;
  bool try_reopen() noexcept;
  CanReceiveResult wait_for_interface(core::TimeNs deadline_ns) noexcept;
  CanReceiveResult read_frames(std::span<can::CanFrame> out) noexcept;
  bool convert(std::size_t message, can::CanFrame& frame) noexcept;
  CanReceiveResult fail(int error_number) noexcept;

  OwnedFd fd_;
  SocketCanSourceConfig config_;
  CanSocketOpener opener_;
  SocketCanInfo info_;
  SocketCanCounters counters_;
  ReopenBackoff backoff_;
  core::TimeNs next_reopen_ns_ = 0;  // CLOCK_MONOTONIC; meaningful while the interface is down
  int down_error_ = 0;               // the errno that took the interface down
  std::uint32_t kernel_dropped_seen_ = 0;  // SO_RXQ_OVFL's running count on the current socket
  CanSocketAttempt last_reopen_failure_;
  std::unique_ptr<Scratch> scratch_;
};

struct SocketCanOpenResult {
  std::optional<SocketCanSource> source;  // engaged on success
  std::string error;                      // empty on success
};

}  // namespace lrodom::drivers::io
