#pragma once
// A file descriptor with exactly one owner: closed when its owner goes or takes another, moved
// but never copied, so a socket can neither leak nor be closed twice. The sources' sockets are
// held in one.

#include <unistd.h>

#include <utility>

namespace lrodom::drivers::io {

class OwnedFd {
 public:
  OwnedFd() noexcept = default;
  explicit OwnedFd(int fd) noexcept : fd_(fd) {}
  OwnedFd(OwnedFd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  OwnedFd& operator=(OwnedFd&& other) noexcept {
    if (this != &other) reset(std::exchange(other.fd_, -1));
    return *this;
  }
  OwnedFd(const OwnedFd&) = delete;
  OwnedFd& operator=(const OwnedFd&) = delete;
  ~OwnedFd() { reset(); }

  int get() const noexcept { return fd_; }  // -1 when it holds none
  bool valid() const noexcept { return fd_ >= 0; }
  // Closes the one it holds, if any, and holds `fd` (-1: none).
  void reset(int fd = -1) noexcept {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_ = -1;
};

}  // namespace lrodom::drivers::io
