#include "drivers/io/udp_socket_source.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <ctime>
#include <utility>

#include "drivers/io/socket_options.hpp"

namespace lrodom::drivers::io {

// Preallocated so that receive_batch allocates nothing. The headers are re-pointed on every call
// (at the caller's payload buffers and at this block), so moving the source never leaves a stale
// pointer behind.
struct UdpSocketSource::Scratch {
  std::array<mmsghdr, kMaxBatch> headers{};
  std::array<iovec, kMaxBatch> iovecs{};
  std::array<sockaddr_in, kMaxBatch> peers{};
  std::array<detail::ControlBuffer, kMaxBatch> controls{};
};

namespace {

using detail::clock_now;
using detail::ControlData;
using detail::errno_text;
using detail::read_control;
using detail::read_receive_buffer;
using detail::set_int_option;

std::optional<in_addr> parse_ipv4(const std::string& text) {
  in_addr address{};
  if (::inet_pton(AF_INET, text.c_str(), &address) != 1) return std::nullopt;
  return address;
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
    const detail::ReceiveBufferResult buffer =
        detail::set_receive_buffer(fd, config.receive_buffer_bytes);
    if (!buffer.ok) return os_failure("setsockopt SO_RCVBUF", errno);
    info.effective_receive_buffer_bytes = buffer.effective_bytes;
    info.receive_buffer_forced = buffer.forced;
    info.receive_buffer_clamped = buffer.clamped;
  } else {
    info.effective_receive_buffer_bytes = read_receive_buffer(fd);
  }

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

// Here, where Scratch is complete.
UdpSocketSource::UdpSocketSource(UdpSocketSource&& other) noexcept = default;
UdpSocketSource& UdpSocketSource::operator=(UdpSocketSource&& other) noexcept = default;
UdpSocketSource::~UdpSocketSource() = default;

ReceiveResult UdpSocketSource::receive_batch(std::span<ReceivedDatagram> out,
                                             int timeout_ms) noexcept {
  if (!scratch_) return fail(EBADF);  // moved from
  if (out.empty()) return {};

  pollfd waiter{fd_.get(), POLLIN, 0};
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
      ::recvmmsg(fd_.get(), s.headers.data(), static_cast<unsigned int>(wanted), MSG_DONTWAIT, nullptr);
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
    if (control.drop_count) counters_.kernel_dropped = *control.drop_count;
    datagram.kernel_timestamp = kernel_time.has_value();
    if (!kernel_time && !read_time) read_time = clock_now(CLOCK_REALTIME);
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
  detail::count_receive_error(counters_, error_number);
  return {ReceiveStatus::kError, 0, error_number};
}

}  // namespace lrodom::drivers::io
