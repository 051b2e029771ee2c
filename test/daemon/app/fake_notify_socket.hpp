#pragma once
// What systemd's manager would receive from a Type=notify service: a datagram socket bound at a
// path, named to the service in NOTIFY_SOCKET, each sd_notify() one datagram of
// newline-separated assignments.

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace lrodom::test {

class FakeNotifySocket {
 public:
  // Binds at `path` and sets NOTIFY_SOCKET to it (children started after this inherit it).
  explicit FakeNotifySocket(std::string path) : path_(std::move(path)) {
    ::unlink(path_.c_str());
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    if (path_.size() >= sizeof a.sun_path) throw std::runtime_error(path_ + ": too long");
    path_.copy(a.sun_path, path_.size());
    if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      throw std::runtime_error(path_ + ": cannot bind a notify socket");
    }
    ::setenv("NOTIFY_SOCKET", path_.c_str(), 1);
  }
  ~FakeNotifySocket() {
    ::unsetenv("NOTIFY_SOCKET");
    ::close(fd_);
    ::unlink(path_.c_str());
  }
  FakeNotifySocket(const FakeNotifySocket&) = delete;
  FakeNotifySocket& operator=(const FakeNotifySocket&) = delete;

  // The next datagram within `limit`, or nullopt.
  std::optional<std::string> next(std::chrono::milliseconds limit) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(limit.count())) <= 0) return std::nullopt;
    char buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n < 0) return std::nullopt;
    return std::string(buf, static_cast<std::size_t>(n));
  }

  // Every datagram until one contains `text` (included) or `limit` passes without it.
  std::vector<std::string> until(const std::string& text, std::chrono::milliseconds limit) {
    std::vector<std::string> got;
    const auto deadline = std::chrono::steady_clock::now() + limit;
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return got;
      std::optional<std::string> m = next(left);
      if (!m) return got;
      got.push_back(*m);
      if (m->find(text) != std::string::npos) return got;
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace lrodom::test
