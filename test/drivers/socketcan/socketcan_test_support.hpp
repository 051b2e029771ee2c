#pragma once
// Shared by the SocketCanSource tests: kernel frames laid out byte by byte, a socketpair that
// carries them like a CAN_RAW socket, and a loop that collects a known number of frames.

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <bit>
#include <chrono>
#include <cstdint>
#include <ctime>
#include <initializer_list>
#include <span>
#include <vector>

#include "core/common/time.hpp"
#include "drivers/can/can_frame.hpp"
#include "drivers/io/socketcan_source.hpp"

namespace lrodom::drivers::io::test_support {

// The kernel writes can_id in host byte order; these layouts are written for little-endian hosts.
static_assert(std::endian::native == std::endian::little);

inline constexpr std::uint32_t kEffFlag = 0x80000000;  // CAN_EFF_FLAG
inline constexpr std::uint32_t kRtrFlag = 0x40000000;  // CAN_RTR_FLAG
inline constexpr std::uint32_t kErrFlag = 0x20000000;  // CAN_ERR_FLAG

// struct can_frame (16 bytes): can_id at 0, len at 4, __pad at 5, __res0 at 6, len8_dlc at 7,
// data[8] at 8.
inline std::vector<std::uint8_t> classic_bytes(std::uint32_t can_id, std::uint8_t len,
                                               std::initializer_list<std::uint8_t> data,
                                               std::uint8_t len8_dlc = 0) {
  std::vector<std::uint8_t> bytes(16, 0);
  bytes[0] = static_cast<std::uint8_t>(can_id);
  bytes[1] = static_cast<std::uint8_t>(can_id >> 8);
  bytes[2] = static_cast<std::uint8_t>(can_id >> 16);
  bytes[3] = static_cast<std::uint8_t>(can_id >> 24);
  bytes[4] = len;
  bytes[7] = len8_dlc;
  std::size_t at = 8;
  for (const std::uint8_t b : data) bytes.at(at++) = b;
  return bytes;
}

// struct canfd_frame (72 bytes): can_id at 0, len at 4, flags at 5, __res0 at 6, __res1 at 7,
// data[64] at 8.
inline std::vector<std::uint8_t> fd_bytes(std::uint32_t can_id, std::uint8_t len,
                                          std::uint8_t flags, std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> bytes(72, 0);
  bytes[0] = static_cast<std::uint8_t>(can_id);
  bytes[1] = static_cast<std::uint8_t>(can_id >> 8);
  bytes[2] = static_cast<std::uint8_t>(can_id >> 16);
  bytes[3] = static_cast<std::uint8_t>(can_id >> 24);
  bytes[4] = len;
  bytes[5] = flags;
  for (std::size_t i = 0; i < data.size(); ++i) bytes.at(8 + i) = data[i];
  return bytes;
}

inline core::TimeNs clock_ns(clockid_t clock) {
  timespec t{};
  ::clock_gettime(clock, &t);
  return static_cast<core::TimeNs>(t.tv_sec) * core::kNsPerSec + t.tv_nsec;
}
inline core::TimeNs realtime_now() { return clock_ns(CLOCK_REALTIME); }
inline core::TimeNs monotonic_now() { return clock_ns(CLOCK_MONOTONIC); }

// A connected SOCK_SEQPACKET pair: message boundaries are kept, as a CAN_RAW socket keeps
// frames. reader goes to a source, which closes it; writer stays with the test.
struct FramePair {
  FramePair() {
    std::array<int, 2> fds{-1, -1};
    EXPECT_EQ(::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, fds.data()), 0);
    reader = fds[0];
    writer = fds[1];
  }
  FramePair(const FramePair&) = delete;
  FramePair& operator=(const FramePair&) = delete;
  ~FramePair() { ::close(writer); }

  void enable_timestamps() const {
    const int on = 1;
    EXPECT_EQ(::setsockopt(reader, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on)), 0);
  }
  void send(std::span<const std::uint8_t> bytes) const {
    EXPECT_EQ(::send(writer, bytes.data(), bytes.size(), 0), static_cast<ssize_t>(bytes.size()));
  }

  int reader = -1;
  int writer = -1;
};

struct Collected {
  std::vector<can::CanFrame> frames;
  std::vector<CanReceiveResult> results;  // every call's result, in order
};

// Calls receive_batch until `wanted` frames arrived or two seconds passed.
inline Collected receive_n(SocketCanSource& source, std::size_t wanted,
                           std::size_t batch = kMaxCanBatch) {
  Collected got;
  std::vector<can::CanFrame> out(batch);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.frames.size() < wanted && std::chrono::steady_clock::now() < give_up) {
    const CanReceiveResult result = source.receive_batch(out, 50);
    got.results.push_back(result);
    for (int i = 0; i < result.count; ++i) got.frames.push_back(out[static_cast<std::size_t>(i)]);
  }
  return got;
}

}  // namespace lrodom::drivers::io::test_support
