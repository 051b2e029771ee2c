#pragma once
// What the UDP and SocketCAN sources do alike with their sockets: setting and reading back
// options, sizing the receive buffer, reading the control messages of a received message (the
// kernel's receive time and its drop counter), and sorting receive errors into counters.
// Helpers of drivers/io's sources, not an interface of their own.

#include <sys/socket.h>

#include <array>
#include <cstdint>
#include <ctime>
#include <optional>
#include <string>

#include "core/common/time.hpp"

namespace lrodom::drivers::io::detail {

// errno as text ("Address already in use"). Allocates.
std::string errno_text(int error_number);

bool set_int_option(int fd, int level, int name, int value) noexcept;

// SO_RCVBUF as the kernel reports it; 0 if it cannot be read.
int read_receive_buffer(int fd) noexcept;

// Linux keeps twice the requested size; anything less means the request was capped.
bool is_clamped(int effective, int requested) noexcept;

struct ReceiveBufferResult {
  bool ok = false;  // SO_RCVBUF was accepted; errno says why not when false
  int effective_bytes = 0;
  bool forced = false;   // capped at net.core.rmem_max, then obtained with SO_RCVBUFFORCE
  bool clamped = false;  // effective < twice the request
};

// Requests requested_bytes (> 0) of receive buffer. SO_RCVBUFFORCE ignores rmem_max but needs
// CAP_NET_ADMIN; without it (EPERM) the capped size stays and the result reports it.
ReceiveBufferResult set_receive_buffer(int fd, int requested_bytes) noexcept;

// Room for the two control messages the sources ask for (SO_TIMESTAMPNS, SO_RXQ_OVFL), aligned
// as the kernel writes them.
struct alignas(cmsghdr) ControlBuffer {
  std::array<std::uint8_t, CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))>
      bytes;
};

struct ControlData {
  std::optional<core::TimeNs> receive_time;  // SCM_TIMESTAMPNS
  std::optional<std::uint32_t> drop_count;   // SO_RXQ_OVFL: the socket's drops so far
};

ControlData read_control(msghdr& header) noexcept;

// clock_gettime(clock) in nanoseconds.
core::TimeNs clock_now(clockid_t clock) noexcept;

// How the sources sort receive errors that leave the socket open.
enum class ReceiveErrorClass : std::uint8_t {
  kOutOfMemory,  // ENOMEM, ENOBUFS: the kernel is short of memory
  kBadSocket,    // EBADF, ENOTSOCK, EINVAL, EFAULT: not a usable socket
  kOther,
};

ReceiveErrorClass classify_receive_error(int error_number) noexcept;

// Adds one to the counter of error_number's class in any counters struct with the fields
// errors_out_of_memory, errors_bad_socket and errors_other.
template <typename Counters>
void count_receive_error(Counters& counters, int error_number) noexcept {
  switch (classify_receive_error(error_number)) {
    case ReceiveErrorClass::kOutOfMemory:
      ++counters.errors_out_of_memory;
      break;
    case ReceiveErrorClass::kBadSocket:
      ++counters.errors_bad_socket;
      break;
    case ReceiveErrorClass::kOther:
      ++counters.errors_other;
      break;
  }
}

}  // namespace lrodom::drivers::io::detail
