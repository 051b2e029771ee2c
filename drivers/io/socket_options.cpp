#include "drivers/io/socket_options.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

namespace lrodom::drivers::io::detail {

std::string errno_text(int error_number) { return std::generic_category().message(error_number); }

bool set_int_option(int fd, int level, int name, int value) noexcept {
  return ::setsockopt(fd, level, name, &value, sizeof(value)) == 0;
}

int read_receive_buffer(int fd) noexcept {
  int bytes = 0;
  socklen_t size = sizeof(bytes);
  return ::getsockopt(fd, SOL_SOCKET, SO_RCVBUF, &bytes, &size) == 0 ? bytes : 0;
}

bool is_clamped(int effective, int requested) noexcept {
  return static_cast<std::int64_t>(effective) < 2 * static_cast<std::int64_t>(requested);
}

ReceiveBufferResult set_receive_buffer(int fd, int requested_bytes) noexcept {
  ReceiveBufferResult result;
  if (!set_int_option(fd, SOL_SOCKET, SO_RCVBUF, requested_bytes)) return result;  // keeps errno
  result.ok = true;
  if (is_clamped(read_receive_buffer(fd), requested_bytes) &&
      set_int_option(fd, SOL_SOCKET, SO_RCVBUFFORCE, requested_bytes)) {
    result.forced = true;
  }
  result.effective_bytes = read_receive_buffer(fd);
  result.clamped = is_clamped(result.effective_bytes, requested_bytes);
  return result;
}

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
      std::uint32_t drops = 0;
      std::memcpy(&drops, CMSG_DATA(c), sizeof(drops));
      data.drop_count = drops;
    }
  }
  return data;
}

core::TimeNs clock_now(clockid_t clock) noexcept {
  timespec t{};
  ::clock_gettime(clock, &t);
  return core::from_timespec(t);
}

ReceiveErrorClass classify_receive_error(int error_number) noexcept {
  switch (error_number) {
    case ENOMEM:
    case ENOBUFS:
      return ReceiveErrorClass::kOutOfMemory;
    case EBADF:
    case ENOTSOCK:
    case EINVAL:
    case EFAULT:
      return ReceiveErrorClass::kBadSocket;
    default:
      return ReceiveErrorClass::kOther;
  }
}

}  // namespace lrodom::drivers::io::detail
