// Datagrams sent over loopback from a plain socket, received through UdpSocketSource.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include "drivers/io/udp_socket_source.hpp"
#include "udp_test_support.hpp"

namespace lrodom::drivers::io {
namespace {

using test_support::pattern;
using test_support::payload_of;
using test_support::realtime_now;
using test_support::receive_n;
using test_support::UdpSender;

UdpSocketSource open_loopback() {
  UdpSourceConfig config;
  config.bind_address = "127.0.0.1";
  UdpOpenResult opened = UdpSocketSource::open(config);
  EXPECT_TRUE(opened.source.has_value()) << opened.error;
  return std::move(*opened.source);
}

TEST(UdpSocketSourceReceive, DatagramsArriveWholeInOrderWithKernelTimestamps) {
  UdpSocketSource source = open_loopback();
  UdpSender sender;
  const std::vector<std::size_t> lengths = {1, 60, 512, 1206, 1500, 2048, 0, 33};

  const core::TimeNs before_send = realtime_now();
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    ASSERT_EQ(sender.send_to("127.0.0.1", source.info().local_port,
                             pattern(lengths[i], static_cast<std::uint8_t>(i))),
              0);
  }
  const test_support::Collected got = receive_n(source, lengths.size());
  const core::TimeNs after_receive = realtime_now();

  ASSERT_EQ(got.datagrams.size(), lengths.size());
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    const ReceivedDatagram& d = got.datagrams[i];
    SCOPED_TRACE(i);
    const std::vector<std::uint8_t> sent = pattern(lengths[i], static_cast<std::uint8_t>(i));
    EXPECT_EQ(d.length, lengths[i]);
    EXPECT_FALSE(d.truncated);
    EXPECT_EQ(payload_of(d), sent);
    EXPECT_TRUE(d.kernel_timestamp);
    EXPECT_GE(d.receive_time_ns, before_send);
    EXPECT_LE(d.receive_time_ns, after_receive);
    EXPECT_EQ(d.source_address, test_support::ipv4_host_order("127.0.0.1"));
    EXPECT_EQ(d.source_port, sender.port());
  }
  EXPECT_EQ(source.counters().datagrams, lengths.size());
  EXPECT_EQ(source.counters().without_kernel_timestamp, 0u);
  EXPECT_EQ(source.counters().truncated, 0u);
}

TEST(UdpSocketSourceReceive, RealVelodynePacketArrivesByteIdentical) {
  std::ifstream file("test/data/vlp16_single_packet.bin", std::ios::binary);
  ASSERT_TRUE(file) << "run from the project root";
  const std::vector<std::uint8_t> packet((std::istreambuf_iterator<char>(file)),
                                         std::istreambuf_iterator<char>());
  ASSERT_EQ(packet.size(), 1206u);

  UdpSocketSource source = open_loopback();
  UdpSender sender;
  ASSERT_EQ(sender.send_to("127.0.0.1", source.info().local_port, packet), 0);
  const test_support::Collected got = receive_n(source, 1);

  ASSERT_EQ(got.datagrams.size(), 1u);
  EXPECT_EQ(got.datagrams[0].length, 1206);
  EXPECT_EQ(payload_of(got.datagrams[0]), packet);
}

TEST(UdpSocketSourceReceive, HundredQueuedDatagramsTakeFewCalls) {
  UdpSocketSource source = open_loopback();
  UdpSender sender;
  constexpr std::size_t kCount = 100;
  for (std::size_t i = 0; i < kCount; ++i) {
    ASSERT_EQ(sender.send_to("127.0.0.1", source.info().local_port,
                             pattern(1206, static_cast<std::uint8_t>(i))),
              0);
  }
  const test_support::Collected got = receive_n(source, kCount);

  ASSERT_EQ(got.datagrams.size(), kCount);
  for (std::size_t i = 0; i < kCount; ++i) {
    EXPECT_EQ(got.datagrams[i].payload[0], static_cast<std::uint8_t>(i)) << "order at " << i;
  }
  // Loopback queues every datagram before sendto returns, so ceil(100 / kMaxBatch) calls would
  // do; a little slack keeps the test honest on a loaded machine.
  EXPECT_LE(got.calls_with_data, 4);
  EXPECT_EQ(source.counters().batches, static_cast<std::uint64_t>(got.calls_with_data));
}

TEST(UdpSocketSourceReceive, OversizeDatagramIsFlaggedAndCounted) {
  UdpSocketSource source = open_loopback();
  UdpSender sender;
  const std::vector<std::uint8_t> oversize = pattern(kMaxDatagramBytes + 952, 5);
  ASSERT_EQ(sender.send_to("127.0.0.1", source.info().local_port, oversize), 0);
  ASSERT_EQ(sender.send_to("127.0.0.1", source.info().local_port, pattern(100, 9)), 0);
  const test_support::Collected got = receive_n(source, 2);

  ASSERT_EQ(got.datagrams.size(), 2u);
  EXPECT_TRUE(got.datagrams[0].truncated);
  EXPECT_EQ(got.datagrams[0].length, kMaxDatagramBytes);
  EXPECT_TRUE(std::equal(got.datagrams[0].payload.begin(), got.datagrams[0].payload.end(),
                         oversize.begin()));
  EXPECT_FALSE(got.datagrams[1].truncated);
  EXPECT_EQ(got.datagrams[1].length, 100);
  EXPECT_EQ(source.counters().truncated, 1u);
}

TEST(UdpSocketSourceReceive, TimeoutReturnsAfterAboutTheTimeout) {
  UdpSocketSource source = open_loopback();
  std::vector<ReceivedDatagram> batch(4);
  const auto start = std::chrono::steady_clock::now();
  const ReceiveResult result = source.receive_batch(batch, 50);
  const auto elapsed = std::chrono::steady_clock::now() - start;

  EXPECT_EQ(result.status, ReceiveStatus::kTimeout);
  EXPECT_EQ(to_string(result.status), "timeout");
  EXPECT_EQ(result.count, 0);
  // Bounds only: poll never returns early, and a noisy machine may return late.
  EXPECT_GE(elapsed, std::chrono::milliseconds(45));
  EXPECT_LT(elapsed, std::chrono::seconds(5));
  EXPECT_EQ(source.counters().timeouts, 1u);
}

TEST(UdpSocketSourceReceive, ReaderLoopSeesStopRequestWithinItsTimeout) {
  UdpSocketSource source = open_loopback();
  const std::uint16_t port = source.info().local_port;
  // Relaxed: the flag carries no other data, and join() orders everything the reader wrote.
  std::atomic<bool> stop{false};
  // Relaxed: the main thread only waits for the value; it reads no datagram the reader stored.
  std::atomic<int> received{0};
  std::thread reader([&source, &stop, &received] {
    std::vector<ReceivedDatagram> batch(8);
    while (!stop.load(std::memory_order_relaxed)) {
      received.fetch_add(source.receive_batch(batch, 20).count, std::memory_order_relaxed);
    }
  });

  UdpSender sender;
  for (std::uint8_t i = 0; i < 5; ++i) {
    EXPECT_EQ(sender.send_to("127.0.0.1", port, pattern(64, i)), 0);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (received.load(std::memory_order_relaxed) < 5 &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const auto stop_requested = std::chrono::steady_clock::now();
  stop.store(true, std::memory_order_relaxed);
  reader.join();

  EXPECT_EQ(received.load(std::memory_order_relaxed), 5);
  EXPECT_LT(std::chrono::steady_clock::now() - stop_requested, std::chrono::seconds(2));
  EXPECT_EQ(source.counters().datagrams, 5u);
}

TEST(UdpSocketSourceReceive, KernelDropsOnAFullBufferAreCounted) {
  UdpSourceConfig config;
  config.bind_address = "127.0.0.1";
  config.receive_buffer_bytes = 4096;  // the kernel's minimum: a few datagrams fit
  UdpOpenResult opened = UdpSocketSource::open(config);
  ASSERT_TRUE(opened.source) << opened.error;
  UdpSocketSource& source = *opened.source;
  UdpSender sender;
  constexpr std::size_t kSent = 200;
  for (std::size_t i = 0; i < kSent; ++i) {
    ASSERT_EQ(sender.send_to("127.0.0.1", source.info().local_port,
                             pattern(1206, static_cast<std::uint8_t>(i))),
              0);
  }
  std::vector<ReceivedDatagram> batch(kMaxBatch);
  while (source.receive_batch(batch, 200).status == ReceiveStatus::kOk) {
  }
  // The kernel stamps each datagram with the drops before it was queued, so the ones queued
  // before the buffer filled say nothing; the next datagram tells.
  ASSERT_EQ(sender.send_to("127.0.0.1", source.info().local_port, pattern(1206, 0)), 0);
  ASSERT_EQ(receive_n(source, 1).datagrams.size(), 1u);
  const std::uint64_t received = source.counters().datagrams;
  // Nothing was read while 200 x 1206 bytes arrived: most were dropped, and every datagram is
  // either received or counted as dropped.
  EXPECT_GT(source.counters().kernel_dropped, 0u);
  EXPECT_EQ(received + source.counters().kernel_dropped, kSent + 1);
}

}  // namespace
}  // namespace lrodom::drivers::io
