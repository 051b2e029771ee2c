#pragma once
// Whether this kernel offers AF_CAN, for the tests that need a real CAN socket.

#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

namespace lrodom::drivers::io::test_support {

// 0 when a CAN_RAW socket can be created, else socket()'s errno (EAFNOSUPPORT without the can
// module, EPERM or EACCES under a sandbox).
inline int can_socket_errno() {
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) return errno;
  ::close(fd);
  return 0;
}

}  // namespace lrodom::drivers::io::test_support
