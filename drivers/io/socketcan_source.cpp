#include "drivers/io/socketcan_source.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <limits>
#include <utility>

#include "drivers/can/hex_text.hpp"
#include "drivers/io/socket_options.hpp"

namespace lrodom::drivers::io {

static_assert(kMaxCanFilters == CAN_RAW_FILTER_MAX);

// Preallocated so that receive_batch allocates nothing. The headers are re-pointed on every call,
// so moving the source never leaves a stale pointer behind.
struct SocketCanSource::Scratch {
  // One kernel frame: a struct can_frame fills the front, a struct canfd_frame all of it. Aligned
  // as those structs are, although conversion copies fields out with memcpy anyway.
  struct alignas(canfd_frame) Buffer {
    std::array<std::uint8_t, CANFD_MTU> bytes;
  };
  std::array<mmsghdr, kMaxCanBatch> headers{};
  std::array<iovec, kMaxCanBatch> iovecs{};
  std::array<Buffer, kMaxCanBatch> buffers{};
  std::array<detail::ControlBuffer, kMaxCanBatch> controls{};
};

namespace {

constexpr core::TimeNs kForever = std::numeric_limits<core::TimeNs>::max();

using can::hex_text;
using detail::clock_now;
using detail::ControlData;
using detail::errno_text;
using detail::read_control;
using detail::read_receive_buffer;
using detail::set_int_option;

std::uint32_t id_mask(bool extended) noexcept {
  return extended ? can::kExtendedIdMask : can::kStandardIdMask;
}

// The kernel compares (frame id & mask) == (filter id & mask) over the id with its flag bits, so
// CAN_EFF_FLAG in the mask makes the frame format part of the match. CAN_RTR_FLAG stays out of
// the mask: data and remote frames pass alike.
can_filter to_kernel_filter(const SocketCanFilter& filter) noexcept {
  const std::uint32_t format = filter.extended ? CAN_EFF_FLAG : 0;
  return can_filter{(filter.id & id_mask(filter.extended)) | format,
                    (filter.mask & id_mask(filter.extended)) | CAN_EFF_FLAG};
}

// Opens and configures one CAN_RAW socket as the config asks, allocating nothing: used both by
// open() and by the receive path when it reopens a lost interface.
CanSocketAttempt open_can_socket(const SocketCanSourceConfig& config) noexcept {
  CanSocketAttempt attempt;
  const auto fail = [&attempt](CanOpenStep step, int error_number) {
    if (attempt.fd >= 0) ::close(attempt.fd);
    attempt.fd = -1;
    attempt.failed_step = step;
    attempt.error_number = error_number;
    return attempt;
  };

  // The kernel cuts a longer name to IFNAMSIZ - 1 characters, which could name another
  // interface; no interface has such a name, or an empty one.
  const std::string& name = config.interface_name;
  if (name.empty() || name.size() >= IFNAMSIZ) return fail(CanOpenStep::kInterfaceIndex, ENODEV);
  if (config.filters.size() > kMaxCanFilters) return fail(CanOpenStep::kFilter, EINVAL);

  attempt.fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (attempt.fd < 0) return fail(CanOpenStep::kSocket, errno);
  const int fd = attempt.fd;

  ifreq request{};
  std::memcpy(request.ifr_name, name.data(), name.size());
  if (::ioctl(fd, SIOCGIFINDEX, &request) != 0) return fail(CanOpenStep::kInterfaceIndex, errno);
  const int interface_index = request.ifr_ifindex;

  if (!set_int_option(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, 1)) {
    return fail(CanOpenStep::kFdFrames, errno);
  }
  // No filter list keeps the kernel's default, which passes every data frame.
  if (!config.filters.empty()) {
    std::array<can_filter, kMaxCanFilters> filters{};
    std::transform(config.filters.begin(), config.filters.end(), filters.begin(), to_kernel_filter);
    const auto bytes = static_cast<socklen_t>(config.filters.size() * sizeof(can_filter));
    if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters.data(), bytes) != 0) {
      return fail(CanOpenStep::kFilter, errno);
    }
  }
  if (config.error_classes != 0) {
    const can_err_mask_t classes = config.error_classes & can::kAllErrorClasses;
    if (::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &classes, sizeof(classes)) != 0) {
      return fail(CanOpenStep::kErrorFilter, errno);
    }
  }
  if (!set_int_option(fd, SOL_SOCKET, SO_TIMESTAMPNS, 1)) {
    return fail(CanOpenStep::kTimestamps, errno);
  }
  if (!set_int_option(fd, SOL_SOCKET, SO_RXQ_OVFL, 1)) {
    return fail(CanOpenStep::kDropCounter, errno);
  }

  SocketCanInfo& info = attempt.info;
  info.interface_index = interface_index;
  info.requested_receive_buffer_bytes = config.receive_buffer_bytes;
  if (config.receive_buffer_bytes > 0) {
    const detail::ReceiveBufferResult buffer =
        detail::set_receive_buffer(fd, config.receive_buffer_bytes);
    if (!buffer.ok) return fail(CanOpenStep::kReceiveBuffer, errno);
    info.effective_receive_buffer_bytes = buffer.effective_bytes;
    info.receive_buffer_forced = buffer.forced;
    info.receive_buffer_clamped = buffer.clamped;
  } else {
    info.effective_receive_buffer_bytes = read_receive_buffer(fd);
  }

  sockaddr_can local{};
  local.can_family = AF_CAN;
  local.can_ifindex = interface_index;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof(local)) != 0) {
    return fail(CanOpenStep::kBind, errno);
  }
  // Binding to a down interface succeeds and only makes the first read fail with ENETDOWN; ask
  // directly, so a reopen attempt fails (and backs off) while the interface is still down.
  if (::ioctl(fd, SIOCGIFFLAGS, &request) != 0) return fail(CanOpenStep::kInterfaceFlags, errno);
  if ((request.ifr_flags & IFF_UP) == 0) return fail(CanOpenStep::kInterfaceDown, ENETDOWN);
  return attempt;
}

bool takes_interface_down(int error_number) noexcept {
  return error_number == ENETDOWN || error_number == ENODEV || error_number == ENXIO;
}

std::string validate(const SocketCanSourceConfig& config) {
  const std::string& name = config.interface_name;
  if (name.empty() || name.size() >= IFNAMSIZ) {
    return "interface_name '" + name + "' is not 1.." + std::to_string(IFNAMSIZ - 1) +
           " characters";
  }
  if (config.filters.size() > kMaxCanFilters) {
    return "filters: " + std::to_string(config.filters.size()) + " entries, the kernel takes " +
           std::to_string(kMaxCanFilters) + " at most";
  }
  for (std::size_t i = 0; i < config.filters.size(); ++i) {
    const SocketCanFilter& filter = config.filters[i];
    const std::uint32_t allowed = id_mask(filter.extended);
    const char* bits = filter.extended ? "29 bits" : "11 bits (set extended for 29-bit ids)";
    const std::string key = "filters[" + std::to_string(i) + "].";
    if ((filter.id & ~allowed) != 0) {
      return key + "id " + hex_text(filter.id) + " does not fit " + bits;
    }
    if ((filter.mask & ~allowed) != 0) {
      return key + "mask " + hex_text(filter.mask) + " does not fit " + bits;
    }
  }
  if ((config.error_classes & ~can::kAllErrorClasses) != 0) {
    return "error_classes " + hex_text(config.error_classes) + " has bits outside " +
           hex_text(can::kAllErrorClasses);
  }
  if (config.receive_buffer_bytes < 0) {
    return "receive_buffer_bytes " + std::to_string(config.receive_buffer_bytes) +
           " is negative (0 keeps the kernel default)";
  }
  if (config.reopen_initial_delay_ms <= 0) {
    return "reopen_initial_delay_ms " + std::to_string(config.reopen_initial_delay_ms) +
           " is not positive";
  }
  if (config.reopen_max_delay_ms < config.reopen_initial_delay_ms) {
    return "reopen_max_delay_ms " + std::to_string(config.reopen_max_delay_ms) +
           " is below reopen_initial_delay_ms " + std::to_string(config.reopen_initial_delay_ms);
  }
  return {};
}

ReopenBackoff make_backoff(const SocketCanSourceConfig& config) noexcept {
  return ReopenBackoff(config.reopen_initial_delay_ms * core::kNsPerMs,
                       config.reopen_max_delay_ms * core::kNsPerMs);
}

}  // namespace

std::string_view to_string(CanOpenStep step) noexcept {
  switch (step) {
    case CanOpenStep::kNone:
      return "none";
    case CanOpenStep::kSocket:
      return "socket(AF_CAN)";
    case CanOpenStep::kInterfaceIndex:
      return "ioctl SIOCGIFINDEX";
    case CanOpenStep::kFdFrames:
      return "setsockopt CAN_RAW_FD_FRAMES";
    case CanOpenStep::kFilter:
      return "setsockopt CAN_RAW_FILTER";
    case CanOpenStep::kErrorFilter:
      return "setsockopt CAN_RAW_ERR_FILTER";
    case CanOpenStep::kTimestamps:
      return "setsockopt SO_TIMESTAMPNS";
    case CanOpenStep::kDropCounter:
      return "setsockopt SO_RXQ_OVFL";
    case CanOpenStep::kReceiveBuffer:
      return "setsockopt SO_RCVBUF";
    case CanOpenStep::kBind:
      return "bind";
    case CanOpenStep::kInterfaceFlags:
      return "ioctl SIOCGIFFLAGS";
    case CanOpenStep::kInterfaceDown:
      return "interface up check";
  }
  return "unknown";
}

std::string describe_open_failure(std::string_view interface_name,
                                  const CanSocketAttempt& attempt) {
  std::string message(interface_name);
  if (attempt.failed_step == CanOpenStep::kInterfaceDown) return message + ": interface is down";
  return message + ": " + std::string(to_string(attempt.failed_step)) +
         " failed: " + errno_text(attempt.error_number);
}

std::string_view to_string(CanReceiveStatus status) noexcept {
  switch (status) {
    case CanReceiveStatus::kOk:
      return "ok";
    case CanReceiveStatus::kTimeout:
      return "timeout";
    case CanReceiveStatus::kInterrupted:
      return "interrupted";
    case CanReceiveStatus::kInterfaceDown:
      return "interface down";
    case CanReceiveStatus::kError:
      return "error";
  }
  return "unknown";
}

SocketCanOpenResult SocketCanSource::open(const SocketCanSourceConfig& config) {
  const std::string invalid = validate(config);
  if (!invalid.empty()) {
    const std::string& name = config.interface_name;
    return {std::nullopt, (name.empty() ? std::string("socketcan") : name) + ": " + invalid};
  }
  const CanSocketAttempt attempt = open_can_socket(config);
  if (attempt.failed_step != CanOpenStep::kNone) {
    return {std::nullopt, describe_open_failure(config.interface_name, attempt)};
  }
  return {SocketCanSource(attempt.fd, config, {}, attempt.info), {}};
}

SocketCanSource::SocketCanSource(int fd, SocketCanSourceConfig config, CanSocketOpener opener)
    : SocketCanSource(fd, std::move(config), std::move(opener),
                      SocketCanInfo{0, 0, fd >= 0 ? read_receive_buffer(fd) : 0, false, false}) {}

SocketCanSource::SocketCanSource(int fd, SocketCanSourceConfig config, CanSocketOpener opener,
                                 const SocketCanInfo& info)
    : fd_(fd),
      config_(std::move(config)),
      opener_(std::move(opener)),
      info_(info),
      backoff_(make_backoff(config_)),
      scratch_(std::make_unique<Scratch>()) {}

// Here, where Scratch is complete.
SocketCanSource::SocketCanSource(SocketCanSource&& other) noexcept = default;
SocketCanSource& SocketCanSource::operator=(SocketCanSource&& other) noexcept = default;
SocketCanSource::~SocketCanSource() = default;

CanReceiveResult SocketCanSource::receive_batch(std::span<can::CanFrame> out,
                                                int timeout_ms) noexcept {
  if (!scratch_) return fail(EBADF);  // moved from
  if (out.empty()) return {};

  int wait_ms = timeout_ms;
  if (!fd_.valid()) {
    const core::TimeNs deadline_ns =
        timeout_ms < 0 ? kForever : clock_now(CLOCK_MONOTONIC) + timeout_ms * core::kNsPerMs;
    const CanReceiveResult reopened = wait_for_interface(deadline_ns);
    if (reopened.status != CanReceiveStatus::kOk) return reopened;
    if (timeout_ms >= 0) {  // what is left of the timeout, rounded down so as not to overrun it
      const core::TimeNs left_ns =
          std::max<core::TimeNs>(deadline_ns - clock_now(CLOCK_MONOTONIC), 0);
      wait_ms = static_cast<int>(left_ns / core::kNsPerMs);
    }
  }

  pollfd waiter{fd_.get(), POLLIN, 0};
  const int ready = ::poll(&waiter, 1, wait_ms);
  if (ready == 0) {
    ++counters_.timeouts;
    return {CanReceiveStatus::kTimeout, 0, 0, true};
  }
  if (ready < 0) {
    const int error_number = errno;
    if (error_number != EINTR) return fail(error_number);
    ++counters_.interrupted;
    return {CanReceiveStatus::kInterrupted, 0, 0};
  }
  if ((waiter.revents & POLLNVAL) != 0) return fail(EBADF);
  // POLLERR (the interface went down) falls through: recvmmsg reports the pending error.
  return read_frames(out);
}

CanReceiveResult SocketCanSource::wait_for_interface(core::TimeNs deadline_ns) noexcept {
  for (;;) {
    if (clock_now(CLOCK_MONOTONIC) >= next_reopen_ns_ && try_reopen()) return {};
    if (clock_now(CLOCK_MONOTONIC) >= deadline_ns) {
      return {CanReceiveStatus::kInterfaceDown, 0, down_error_, true};
    }
    const core::TimeNs wake_ns = std::min(next_reopen_ns_, deadline_ns);
    const timespec wake{static_cast<std::time_t>(wake_ns / core::kNsPerSec),
                        static_cast<long>(wake_ns % core::kNsPerSec)};
    // Absolute, so an early wake-up or a slow loop never stretches the wait.
    if (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &wake, nullptr) == EINTR) {
      ++counters_.interrupted;
      return {CanReceiveStatus::kInterrupted, 0, 0};
    }
  }
}

bool SocketCanSource::try_reopen() noexcept {
  ++counters_.reopen_attempts;
  CanSocketAttempt attempt = opener_ ? opener_() : open_can_socket(config_);
  if (attempt.failed_step == CanOpenStep::kNone && attempt.fd >= 0) {
    fd_.reset(attempt.fd);
    info_ = attempt.info;
    ++counters_.reopens;
    backoff_.reset();
    down_error_ = 0;
    kernel_dropped_seen_ = 0;  // SO_RXQ_OVFL counts per socket
    return true;
  }
  if (attempt.fd >= 0) ::close(attempt.fd);  // a failure that still handed out a socket
  attempt.fd = -1;
  last_reopen_failure_ = attempt;
  next_reopen_ns_ = clock_now(CLOCK_MONOTONIC) + backoff_.next_delay_ns();
  return false;
}

CanReceiveResult SocketCanSource::go_down(int error_number) noexcept {
  switch (error_number) {
    case ENETDOWN:
      ++counters_.closed_on_enetdown;
      break;
    case ENODEV:
      ++counters_.closed_on_enodev;
      break;
    default:
      ++counters_.closed_on_enxio;
      break;
  }
  fd_.reset();
  down_error_ = error_number;
  next_reopen_ns_ = clock_now(CLOCK_MONOTONIC) + backoff_.next_delay_ns();
  return {CanReceiveStatus::kInterfaceDown, 0, error_number, true};
}

CanReceiveResult SocketCanSource::read_frames(std::span<can::CanFrame> out) noexcept {
  Scratch& s = *scratch_;
  const std::size_t wanted = std::min(out.size(), kMaxCanBatch);
  for (std::size_t i = 0; i < wanted; ++i) {
    s.iovecs[i] = iovec{s.buffers[i].bytes.data(), s.buffers[i].bytes.size()};
    msghdr& header = s.headers[i].msg_hdr;
    header.msg_name = nullptr;  // bound to one interface: the sender's address adds nothing
    header.msg_namelen = 0;
    header.msg_iov = &s.iovecs[i];
    header.msg_iovlen = 1;
    header.msg_control = s.controls[i].bytes.data();
    header.msg_controllen = s.controls[i].bytes.size();
    header.msg_flags = 0;
  }
  // MSG_DONTWAIT: take what is queued now. Blocking here would wait for all `wanted` frames, and
  // recvmmsg's own timeout is only checked after each frame arrives.
  const int received =
      ::recvmmsg(fd_.get(), s.headers.data(), static_cast<unsigned int>(wanted), MSG_DONTWAIT, nullptr);
  if (received < 0) {
    const int error_number = errno;
    if (error_number == EAGAIN) {
      ++counters_.spurious_wakeups;
      return {CanReceiveStatus::kOk, 0, 0, true};
    }
    if (error_number == EINTR) {
      ++counters_.interrupted;
      return {CanReceiveStatus::kInterrupted, 0, 0};
    }
    if (takes_interface_down(error_number)) return go_down(error_number);
    return fail(error_number);
  }

  std::optional<core::TimeNs> read_time;  // read once per batch, and only if a frame needs it
  std::size_t written = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(received); ++i) {
    const ControlData control = read_control(s.headers[i].msg_hdr);
    if (control.drop_count) {
      // A running count per socket; unsigned subtraction survives its wrap-around.
      counters_.kernel_dropped += *control.drop_count - kernel_dropped_seen_;
      kernel_dropped_seen_ = *control.drop_count;
    }
    can::CanFrame& frame = out[written];
    if (!convert(i, frame)) continue;
    if (!control.receive_time && !read_time) read_time = clock_now(CLOCK_REALTIME);
    frame.time_ns = control.receive_time ? *control.receive_time : *read_time;
    counters_.without_kernel_timestamp += control.receive_time ? 0 : 1;
    counters_.fd_frames += frame.fd() ? 1 : 0;
    counters_.error_frames += frame.error() ? 1 : 0;
    ++written;
  }
  counters_.frames += written;
  if (received > 0) ++counters_.batches;  // whether or not any message became a frame
  // Fewer messages than asked for: the queue is empty now.
  return {CanReceiveStatus::kOk, static_cast<int>(written), 0,
          static_cast<std::size_t>(received) < wanted};
}

// Turns message `message` of the last batch, laid out as linux/can.h's struct can_frame or struct
// canfd_frame (the read size tells which), into `frame`. False for a message that is neither.
bool SocketCanSource::convert(std::size_t message, can::CanFrame& frame) noexcept {
  const mmsghdr& header = scratch_->headers[message];
  const std::uint8_t* bytes = scratch_->buffers[message].bytes.data();
  const bool classic = header.msg_len == CAN_MTU;
  if ((header.msg_hdr.msg_flags & MSG_TRUNC) != 0 || (!classic && header.msg_len != CANFD_MTU)) {
    ++counters_.wrong_size;
    return false;
  }
  // The two structs share the id and len fields at the same offsets, and data at offset 8.
  canid_t raw_id = 0;
  std::memcpy(&raw_id, bytes + offsetof(can_frame, can_id), sizeof(raw_id));
  // The kernel builds error frames as struct can_frame only, and a candump log cannot hold an FD
  // one either: such a message is not a frame this source can hand on.
  if (!classic && (raw_id & CAN_ERR_FLAG) != 0) {
    ++counters_.wrong_size;
    return false;
  }
  const std::uint8_t len = bytes[offsetof(can_frame, len)];
  if (len > (classic ? CAN_MAX_DLEN : CANFD_MAX_DLEN)) {
    ++counters_.bad_length;
    return false;
  }

  frame = can::CanFrame{};
  frame.bus = config_.bus;
  frame.len = len;
  if ((raw_id & CAN_ERR_FLAG) != 0) {
    // As a candump log gives it (capture::parse_candump_line): the class bits without
    // CAN_ERR_FLAG, kError alone (CAN_EFF_FLAG and CAN_RTR_FLAG mean nothing here), len and data
    // as received.
    frame.id = raw_id & CAN_ERR_MASK;
    frame.flags = can::kError;
  } else if ((raw_id & CAN_EFF_FLAG) != 0) {
    frame.id = raw_id & CAN_EFF_MASK;
    frame.flags = can::kExtendedId;
  } else {
    frame.id = raw_id & CAN_SFF_MASK;
  }

  if (classic) {
    // Only a full frame can carry a DLC of 9..15 (it still has 8 data bytes).
    const std::uint8_t len8_dlc = bytes[offsetof(can_frame, len8_dlc)];
    const bool long_dlc =
        len == CAN_MAX_DLEN && len8_dlc > CAN_MAX_DLEN && len8_dlc <= CAN_MAX_RAW_DLC;
    frame.raw_dlc = long_dlc ? len8_dlc : 0;
    // As in the kernel's struct and in candump logs, a remote frame's len is the length it
    // requests; it carries no data.
    if ((raw_id & CAN_RTR_FLAG) != 0 && !frame.error()) frame.flags |= can::kRemote;
  } else {
    // CAN FD has no remote frames; the RTR bit of an FD frame means nothing and is dropped.
    const std::uint8_t fd_flags = bytes[offsetof(canfd_frame, flags)];
    frame.flags |= can::kFd;
    if ((fd_flags & CANFD_BRS) != 0) frame.flags |= can::kBitRateSwitch;
    if ((fd_flags & CANFD_ESI) != 0) frame.flags |= can::kErrorStateIndicator;
  }
  if (!frame.remote()) std::memcpy(frame.data.data(), bytes + offsetof(can_frame, data), len);
  return true;
}

CanReceiveResult SocketCanSource::fail(int error_number) noexcept {
  detail::count_receive_error(counters_, error_number);
  return {CanReceiveStatus::kError, 0, error_number};
}

}  // namespace lrodom::drivers::io
