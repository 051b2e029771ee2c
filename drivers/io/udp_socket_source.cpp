#include "drivers/io/udp_socket_source.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <system_error>
#include <utility>

namespace lrodom::drivers::io {

// Preallocated so that receive_batch allocates nothing. The headers are re-pointed on every call
// (at the caller's payload buffers and at this block), so moving the source never leaves a stale
// pointer behind.
struct UdpSocketSource::Scratch {
  // Room for the two control messages the source asks for (receive time, drop counter),
  // aligned as the kernel writes them.
  struct alignas(cmsghdr) Control {
    std::array<std::uint8_t, CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))>
        bytes;
  };
  std::array<mmsghdr, kMaxBatch> headers{};
  std::array<iovec, kMaxBatch> iovecs{};
  std::array<sockaddr_in, kMaxBatch> peers{};
  std::array<Control, kMaxBatch> controls{};
};

namespace {

std::string errno_text(int error_number) { return std::generic_category().message(error_number); }

std::optional<in_addr> parse_ipv4(const std::string& text) {
  in_addr address{};
  if (::inet_pton(AF_INET, text.c_str(), &address) != 1) return std::nullopt;
  return address;
}

bool set_int_option(int fd, int level, int name, int value) noexcept {
  return ::setsockopt(fd, level, name, &value, sizeof(value)) == 0;
}

int read_receive_buffer(int fd) noexcept {
  int bytes = 0;
  socklen_t size = sizeof(bytes);
  return ::getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, &size) == 0 ? bytes : 0;
}

// Linux keeps twice the requested size; anything less means the request was capped.
bool is_clamped(int effective, int requested) noexcept {
  return static_cast<std::int64_t>(effective) < 2 * static_cast<std::int64_t>(requested);
}

std::uint16_t read_local_port(int fd) noexcept {
  sockaddr_in local{};
  socklen_t size = sizeof(local);
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &size) != 0) return 0;
  return local.sin_family == AF_INET ? ntohs(local.sin_port) : 0;
}

UdpSocketInfo read_info(int fd) noexcept {
  UdpSocketInfo info;
  info.local_port = read_local_port(fd);
  info.effective_receive_buffer_bytes = read_receive_buffer(fd);
  return info;
}

struct ControlData {
  std::optional<core::TimeNs> receive_time;  // SCM_TIMESTAMPNS
  std::optional<std::uint32_t> dropped;      // SO_RXQ_OVFL: the socket's drops so far
};

ControlData read_control(msghdr& header) noexcept {
  ControlData data;
  for (cmsghdr* c = CMSG_FIRSTHDR(&header); c != nullptr; c = CMSG_NXTHDR(&header, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    // CMSG_DATA need not be aligned for the payload type, hence memcpy.
    if (c->cmsg_type == SCM_TIMESTAMPNS && c->cmsg_len >= CMSG_LEN(sizeof(timespec))) {
      timespec t{};
      std::memcpy(&t, CMSG_DATA(c), sizeof(t));
      data.receive_time = core::from_timespec(t);
    } else if (c->cmsg_type == SO_RXQ_OVFL && c->cmsg_len >= CMSG_LEN(sizeof(std::uint32_t))) {
      std::uint32_t dropped = 0;
      std::memcpy(&dropped, CMSG_DATA(c), sizeof(dropped));
      data.dropped = dropped;
    }
  }
  return data;
}

core::TimeNs realtime_now() noexcept {
  timespec t{};
  ::clock_gettime(CLOCK_REALTIME, &t);
  return core::from_timespec(t);
}

}  // namespace

std::string_view to_string(ReceiveStatus status) noexcept {
  switch (status) {
    case ReceiveStatus::kOk:
      return "ok";
    case ReceiveStatus::kTimeout:
      return "timeout";
    case ReceiveStatus::kInterrupted:
      return "interrupted";
    case ReceiveStatus::kError:
      return "error";
  }
  return "unknown";
}

UdpOpenResult UdpSocketSource::open(const UdpSourceConfig& config) {
  const std::string endpoint = "udp " + config.bind_address + ":" + std::to_string(config.port);
  const auto failure = [&endpoint](const std::string& what) {
    return UdpOpenResult{std::nullopt, endpoint + ": " + what};
  };
  const auto os_failure = [&failure](const std::string& step, int error_number) {
    return failure(step + " failed: " + errno_text(error_number));
  };

  const std::optional<in_addr> bind_address = parse_ipv4(config.bind_address);
  if (!bind_address) return failure("bind_address is not an IPv4 address");
  std::optional<in_addr> group;
  std::optional<in_addr> group_interface;
  if (!config.multicast_group.empty()) {
    group = parse_ipv4(config.multicast_group);
    if (!group || !IN_MULTICAST(ntohl(group->s_addr))) {
      return failure("multicast_group " + config.multicast_group +
                     " is not an IPv4 multicast address (224.0.0.0/4)");
    }
    group_interface = parse_ipv4(config.multicast_interface_address);
    if (!group_interface) {
      return failure("multicast_interface_address " + config.multicast_interface_address +
                     " is not an IPv4 address");
    }
  }
  if (config.receive_buffer_bytes < 0) {
    return failure("receive_buffer_bytes " + std::to_string(config.receive_buffer_bytes) +
                   " is negative (0 keeps the kernel default)");
  }

  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return os_failure("socket", errno);
  // Owns fd from here on, so every early return closes it.
  UdpSocketSource source(fd, UdpSocketInfo{});

  if (config.reuse_address && !set_int_option(fd, SOL_SOCKET, SO_REUSEADDR, 1)) {
    return os_failure("setsockopt SO_REUSEADDR", errno);
  }
  if (!set_int_option(fd, SOL_SOCKET, SO_BROADCAST, 1)) {
    return os_failure("setsockopt SO_BROADCAST", errno);
  }
  if (!set_int_option(fd, SOL_SOCKET, SO_TIMESTAMPNS, 1)) {
    return os_failure("setsockopt SO_TIMESTAMPNS", errno);
  }
  // The kernel then reports how many datagrams it dropped for want of buffer space.
  if (!set_int_option(fd, SOL_SOCKET, SO_RXQ_OVFL, 1)) {
    return os_failure("setsockopt SO_RXQ_OVFL", errno);
  }

  UdpSocketInfo info;
  info.requested_receive_buffer_bytes = config.receive_buffer_bytes;
  if (config.receive_buffer_bytes > 0) {
    if (!set_int_option(fd, SOL_SOCKET, SO_RCVBUF, config.receive_buffer_bytes)) {
      return os_failure("setsockopt SO_RCVBUF", errno);
    }
    // SO_RCVBUFFORCE ignores rmem_max but needs CAP_NET_ADMIN; without it (EPERM) the capped
    // size stays and info reports it.
    if (is_clamped(read_receive_buffer(fd), config.receive_buffer_bytes) &&
        set_int_option(fd, SOL_SOCKET, SO_RCVBUFFORCE, config.receive_buffer_bytes)) {
      info.receive_buffer_forced = true;
    }
  }
  info.effective_receive_buffer_bytes = read_receive_buffer(fd);
  info.receive_buffer_clamped =
      config.receive_buffer_bytes > 0 &&
      is_clamped(info.effective_receive_buffer_bytes, config.receive_buffer_bytes);

  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(config.port);
  local.sin_addr = *bind_address;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof(local)) != 0) {
    return os_failure("bind", errno);
  }

  if (group) {
    const ip_mreq membership{*group, *group_interface};
    if (::setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &membership, sizeof(membership)) != 0) {
      const int error_number = errno;  // before building the message, which may allocate
      return os_failure("joining multicast group " + config.multicast_group + " on " +
                            config.multicast_interface_address,
                        error_number);
    }
    // By default Linux hands a socket bound to 0.0.0.0 the datagrams of every group that any
    // socket on the host joined on this port; keep to the configured group.
    if (!set_int_option(fd, IPPROTO_IP, IP_MULTICAST_ALL, 0)) {
      return os_failure("setsockopt IP_MULTICAST_ALL", errno);
    }
  }

  info.local_port = read_local_port(fd);
  source.info_ = info;
  return UdpOpenResult{std::move(source), {}};
}

UdpSocketSource::UdpSocketSource(int fd) : UdpSocketSource(fd, read_info(fd)) {}

UdpSocketSource::UdpSocketSource(int fd, const UdpSocketInfo& info)
    : fd_(fd), info_(info), scratch_(std::make_unique<Scratch>()) {}

UdpSocketSource::UdpSocketSource(UdpSocketSource&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)),
      info_(other.info_),
      counters_(other.counters_),
      scratch_(std::move(other.scratch_)) {}

UdpSocketSource& UdpSocketSource::operator=(UdpSocketSource&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    info_ = other.info_;
    counters_ = other.counters_;
    scratch_ = std::move(other.scratch_);
  }
  return *this;
}

UdpSocketSource::~UdpSocketSource() {
  if (fd_ >= 0) ::close(fd_);
}

ReceiveResult UdpSocketSource::receive_batch(std::span<ReceivedDatagram> out,
                                             int timeout_ms) noexcept {
  if (!scratch_) return fail(EBADF);  // moved from
  if (out.empty()) return {};

  pollfd waiter{fd_, POLLIN, 0};
  const int ready = ::poll(&waiter, 1, timeout_ms);
  if (ready == 0) {
    ++counters_.timeouts;
    return {ReceiveStatus::kTimeout, 0, 0};
  }
  if (ready < 0) {
    const int error_number = errno;
    if (error_number != EINTR) return fail(error_number);
    ++counters_.interrupted;
    return {ReceiveStatus::kInterrupted, 0, 0};
  }
  if ((waiter.revents & POLLNVAL) != 0) return fail(EBADF);

  Scratch& s = *scratch_;
  const std::size_t wanted = std::min(out.size(), kMaxBatch);
  for (std::size_t i = 0; i < wanted; ++i) {
    s.iovecs[i] = iovec{out[i].payload.data(), out[i].payload.size()};
    msghdr& header = s.headers[i].msg_hdr;
    header.msg_name = &s.peers[i];
    header.msg_namelen = sizeof(sockaddr_in);
    header.msg_iov = &s.iovecs[i];
    header.msg_iovlen = 1;
    header.msg_control = s.controls[i].bytes.data();
    header.msg_controllen = s.controls[i].bytes.size();
    header.msg_flags = 0;
  }
  // MSG_DONTWAIT: take what is queued now. Blocking here would wait for all `wanted` datagrams,
  // and recvmmsg's own timeout is only checked after each datagram arrives.
  const int received =
      ::recvmmsg(fd_, s.headers.data(), static_cast<unsigned int>(wanted), MSG_DONTWAIT, nullptr);
  if (received < 0) {
    const int error_number = errno;
    if (error_number == EAGAIN) {  // e.g. a datagram with a bad checksum, dropped after poll
      ++counters_.spurious_wakeups;
      return {};
    }
    if (error_number == EINTR) {
      ++counters_.interrupted;
      return {ReceiveStatus::kInterrupted, 0, 0};
    }
    return fail(error_number);
  }

  std::optional<core::TimeNs> read_time;  // read once per batch, and only if a datagram needs it
  const auto count = static_cast<std::size_t>(received);
  for (std::size_t i = 0; i < count; ++i) {
    mmsghdr& message = s.headers[i];
    ReceivedDatagram& datagram = out[i];
    datagram.length = static_cast<std::uint16_t>(message.msg_len);
    datagram.truncated = (message.msg_hdr.msg_flags & MSG_TRUNC) != 0;
    const ControlData control = read_control(message.msg_hdr);
    const std::optional<core::TimeNs>& kernel_time = control.receive_time;
    if (control.dropped) counters_.kernel_dropped = *control.dropped;
    datagram.kernel_timestamp = kernel_time.has_value();
    if (!kernel_time && !read_time) read_time = realtime_now();
    datagram.receive_time_ns = kernel_time ? *kernel_time : *read_time;
    const sockaddr_in& peer = s.peers[i];
    const bool from_ipv4 =
        message.msg_hdr.msg_namelen >= sizeof(sockaddr_in) && peer.sin_family == AF_INET;
    datagram.source_address = from_ipv4 ? ntohl(peer.sin_addr.s_addr) : 0;
    datagram.source_port = from_ipv4 ? ntohs(peer.sin_port) : 0;
    counters_.truncated += datagram.truncated ? 1 : 0;
    counters_.without_kernel_timestamp += datagram.kernel_timestamp ? 0 : 1;
  }
  counters_.datagrams += count;
  ++counters_.batches;
  return {ReceiveStatus::kOk, received, 0};
}

ReceiveResult UdpSocketSource::fail(int error_number) noexcept {
  switch (error_number) {
    case ENOMEM:
    case ENOBUFS:
      ++counters_.errors_out_of_memory;
      break;
    case EBADF:
    case ENOTSOCK:
    case EINVAL:
    case EFAULT:
      ++counters_.errors_bad_socket;
      break;
    default:
      ++counters_.errors_other;
      break;
  }
  return {ReceiveStatus::kError, 0, error_number};
}

}  // namespace lrodom::drivers::io
