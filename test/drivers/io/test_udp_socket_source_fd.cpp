// UdpSocketSource over an adopted descriptor, its error paths, moves and signals.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include "drivers/io/udp_socket_source.hpp"
#include "udp_test_support.hpp"

namespace lrodom::drivers::io {
namespace {

using test_support::pattern;
using test_support::realtime_now;
using test_support::receive_n;
using test_support::UdpSender;

bool is_open(int fd) { return ::fcntl(fd, F_GETFD) != -1 || errno != EBADF; }

struct DatagramPair {
  DatagramPair() { EXPECT_EQ(::socketpair(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0, fds.data()), 0); }
  ~DatagramPair() { ::close(fds[1]); }  // fds[0] goes to the source, which closes it
  std::array<int, 2> fds{-1, -1};
};

void send_three(int fd) {
  for (std::uint8_t i = 0; i < 3; ++i) {
    const std::vector<std::uint8_t> bytes = pattern(100u + i, i);
    ASSERT_EQ(::send(fd, bytes.data(), bytes.size(), 0), static_cast<ssize_t>(bytes.size()));
  }
}

TEST(UdpSocketSourceFd, SocketpairWithoutTimestampsIsStampedAtReadAndCounted) {
  DatagramPair pair;
  UdpSocketSource source(pair.fds[0]);
  EXPECT_EQ(source.info().local_port, 0);  // not an AF_INET socket

  const core::TimeNs before_send = realtime_now();
  send_three(pair.fds[1]);
  const test_support::Collected got = receive_n(source, 3);
  const core::TimeNs after_receive = realtime_now();

  ASSERT_EQ(got.datagrams.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const ReceivedDatagram& d = got.datagrams[i];
    EXPECT_EQ(d.length, 100 + i);
    EXPECT_EQ(d.payload[0], i);
    EXPECT_FALSE(d.kernel_timestamp);
    EXPECT_GE(d.receive_time_ns, before_send);
    EXPECT_LE(d.receive_time_ns, after_receive);
    EXPECT_EQ(d.source_address, 0u);
    EXPECT_EQ(d.source_port, 0);
  }
  EXPECT_EQ(source.counters().without_kernel_timestamp, 3u);
}

TEST(UdpSocketSourceFd, SocketpairWithTimestampsEnabledGetsKernelTimes) {
  DatagramPair pair;
  const int on = 1;
  ASSERT_EQ(::setsockopt(pair.fds[0], SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof(on)), 0);
  UdpSocketSource source(pair.fds[0]);

  const core::TimeNs before_send = realtime_now();
  send_three(pair.fds[1]);
  const test_support::Collected got = receive_n(source, 3);

  ASSERT_EQ(got.datagrams.size(), 3u);
  for (const ReceivedDatagram& d : got.datagrams) {
    EXPECT_TRUE(d.kernel_timestamp);
    EXPECT_GE(d.receive_time_ns, before_send);
  }
  EXPECT_EQ(source.counters().without_kernel_timestamp, 0u);
}

TEST(UdpSocketSourceFd, NonSocketDescriptorIsAnErrorWithErrno) {
  std::array<int, 2> pipe_fds{};
  ASSERT_EQ(::pipe2(pipe_fds.data(), O_CLOEXEC), 0);
  ASSERT_EQ(::write(pipe_fds[1], "x", 1), 1);  // makes poll report the read end readable
  UdpSocketSource source(pipe_fds[0]);
  std::vector<ReceivedDatagram> batch(4);

  const ReceiveResult result = source.receive_batch(batch, 1000);
  EXPECT_EQ(result.status, ReceiveStatus::kError);
  EXPECT_EQ(result.error_number, ENOTSOCK);
  EXPECT_EQ(source.counters().errors_bad_socket, 1u);
  ::close(pipe_fds[1]);
}

TEST(UdpSocketSourceFd, MovesTransferTheSocketAndCloseTheOneReplaced) {
  UdpSourceConfig config;
  config.bind_address = "127.0.0.1";
  UdpOpenResult first = UdpSocketSource::open(config);
  UdpOpenResult second = UdpSocketSource::open(config);
  ASSERT_TRUE(first.source && second.source) << first.error << second.error;
  const int first_fd = first.source->fd();
  const int second_fd = second.source->fd();
  const std::uint16_t second_port = second.source->info().local_port;

  int kept_fd = -1;
  {
    UdpSocketSource kept(std::move(*first.source));
    EXPECT_EQ(kept.fd(), first_fd);
    kept = std::move(*second.source);
    EXPECT_FALSE(is_open(first_fd));
    EXPECT_EQ(kept.fd(), second_fd);
    EXPECT_EQ(kept.info().local_port, second_port);

    UdpSender sender;
    ASSERT_EQ(sender.send_to("127.0.0.1", second_port, pattern(10, 1)), 0);
    EXPECT_EQ(receive_n(kept, 1).datagrams.size(), 1u);

    std::vector<ReceivedDatagram> batch(1);
    const ReceiveResult moved_from = first.source->receive_batch(batch, 0);
    EXPECT_EQ(moved_from.status, ReceiveStatus::kError);
    EXPECT_EQ(moved_from.error_number, EBADF);
    kept_fd = kept.fd();
  }
  EXPECT_FALSE(is_open(kept_fd));
}

void ignore_signal(int /*signal*/) {}

TEST(UdpSocketSourceFd, SignalDuringWaitReportsInterrupted) {
  struct sigaction action {};
  action.sa_handler = ignore_signal;  // no SA_RESTART; poll is never restarted anyway
  struct sigaction previous {};
  ASSERT_EQ(::sigaction(SIGUSR1, &action, &previous), 0);

  DatagramPair pair;
  UdpSocketSource source(pair.fds[0]);
  ReceiveResult result;
  // Relaxed: it only ends the signalling loop; join() orders the reader's write to result
  // before the checks below.
  std::atomic<bool> done{false};
  std::thread reader([&source, &result, &done] {
    std::vector<ReceivedDatagram> batch(1);
    result = source.receive_batch(batch, 10'000);
    done.store(true, std::memory_order_relaxed);
  });
  // A signal that lands before the reader is inside poll() interrupts nothing; keep sending.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(8);
  while (!done.load(std::memory_order_relaxed) && std::chrono::steady_clock::now() < deadline) {
    ::pthread_kill(reader.native_handle(), SIGUSR1);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  reader.join();
  ::sigaction(SIGUSR1, &previous, nullptr);

  EXPECT_EQ(result.status, ReceiveStatus::kInterrupted);
  EXPECT_EQ(source.counters().interrupted, 1u);
}

}  // namespace
}  // namespace lrodom::drivers::io
