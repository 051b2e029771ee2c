#pragma once
// Shared by the UdpSocketSource tests: a plain sender socket, as a sensor would use, and a loop
// that collects a known number of datagrams.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <ctime>
#include <span>
#include <string>
#include <vector>

#include "core/common/time.hpp"
#include "drivers/io/udp_socket_source.hpp"

namespace lrodom::drivers::io::test_support {

inline core::TimeNs realtime_now() {
  timespec t{};
  ::clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<core::TimeNs>(t.tv_sec) * core::kNsPerSec + t.tv_nsec;
}

inline std::uint32_t ipv4_host_order(const char* text) {
  in_addr address{};
  EXPECT_EQ(::inet_pton(AF_INET, text, &address), 1) << text;
  return ntohl(address.s_addr);
}

// A UDP socket bound to 127.0.0.1 on a free port, with no options set.
class UdpSender {
 public:
  UdpSender() : fd_(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0)) {
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof(local)), 0);
    socklen_t size = sizeof(local);
    EXPECT_EQ(::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &size), 0);
    port_ = ntohs(local.sin_port);
  }
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;
  ~UdpSender() { ::close(fd_); }

  // Returns 0 or the errno of a failed send.
  int send_to(const char* address, std::uint16_t port, std::span<const std::uint8_t> bytes) const {
    sockaddr_in peer{};
    peer.sin_family = AF_INET;
    peer.sin_port = htons(port);
    EXPECT_EQ(::inet_pton(AF_INET, address, &peer.sin_addr), 1) << address;
    const ssize_t sent = ::sendto(fd_, bytes.data(), bytes.size(), 0,
                                  reinterpret_cast<const sockaddr*>(&peer), sizeof(peer));
    return sent == static_cast<ssize_t>(bytes.size()) ? 0 : errno;
  }

  int fd() const { return fd_; }
  std::uint16_t port() const { return port_; }

 private:
  int fd_;
  std::uint16_t port_ = 0;
};

// Bytes 0..length-1 of a pattern that differs per datagram, so order and content both show.
inline std::vector<std::uint8_t> pattern(std::size_t length, std::uint8_t seed) {
  std::vector<std::uint8_t> bytes(length);
  for (std::size_t i = 0; i < length; ++i) bytes[i] = static_cast<std::uint8_t>(seed + i * 7);
  return bytes;
}

inline std::vector<std::uint8_t> payload_of(const ReceivedDatagram& datagram) {
  return {datagram.bytes().begin(), datagram.bytes().end()};
}

struct Collected {
  std::vector<ReceivedDatagram> datagrams;
  int calls_with_data = 0;  // receive_batch calls that returned at least one datagram
};

// Receives until `wanted` datagrams have arrived, an error occurs, or a generous deadline passes.
inline Collected receive_n(UdpSocketSource& source, std::size_t wanted) {
  Collected collected;
  std::vector<ReceivedDatagram> batch(kMaxBatch);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (collected.datagrams.size() < wanted && std::chrono::steady_clock::now() < deadline) {
    const ReceiveResult result = source.receive_batch(batch, 100);
    if (result.status == ReceiveStatus::kError) {
      ADD_FAILURE() << "receive_batch failed: errno " << result.error_number;
      break;
    }
    if (result.count > 0) ++collected.calls_with_data;
    collected.datagrams.insert(collected.datagrams.end(), batch.begin(),
                               batch.begin() + result.count);
  }
  return collected;
}

}  // namespace lrodom::drivers::io::test_support
