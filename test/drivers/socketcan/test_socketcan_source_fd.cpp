// SocketCanSource's read path over an adopted descriptor: a socketpair carrying frames laid out
// as linux/can.h lays them out, byte by byte.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/can.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <array>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "drivers/can/can_frame.hpp"
#include "drivers/capture/candump_line.hpp"
#include "drivers/io/socketcan_source.hpp"
#include "socketcan_test_support.hpp"

namespace lrodom::drivers::io {
namespace {

using test_support::classic_bytes;
using test_support::Collected;
using test_support::fd_bytes;
using test_support::FramePair;
using test_support::kEffFlag;
using test_support::kErrFlag;
using test_support::kRtrFlag;
using test_support::realtime_now;
using test_support::receive_n;

SocketCanSourceConfig config_for_bus(std::uint8_t bus) {
  SocketCanSourceConfig config;
  config.interface_name = "test0";
  config.bus = bus;
  return config;
}

std::vector<std::uint8_t> counting_bytes(std::size_t n, std::uint8_t step) {
  std::vector<std::uint8_t> bytes(n);
  for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<std::uint8_t>(i * step + 1);
  return bytes;
}

// The hand layout above is the truth only if it is linux/can.h's: check it against the structs.
TEST(SocketCanSourceFd, HandLaidBytesMatchTheKernelStructs) {
  static_assert(sizeof(can_frame) == 16 && sizeof(canfd_frame) == 72);
  static_assert(offsetof(can_frame, len) == 4 && offsetof(can_frame, len8_dlc) == 7);
  static_assert(offsetof(can_frame, data) == 8 && offsetof(canfd_frame, flags) == 5);
  static_assert(offsetof(canfd_frame, data) == 8);

  can_frame classic{};
  classic.can_id = CAN_EFF_FLAG | 0x1ABCDEF0;
  classic.len = 8;
  classic.len8_dlc = 13;
  for (std::uint8_t i = 0; i < 8; ++i) classic.data[i] = static_cast<std::uint8_t>(0xA0 + i);
  const std::vector<std::uint8_t> hand_classic =
      classic_bytes(kEffFlag | 0x1ABCDEF0, 8, {0xA0, 0xA1, 0xA2, 0xA3, 0xA4, 0xA5, 0xA6, 0xA7}, 13);
  ASSERT_EQ(hand_classic.size(), sizeof(classic));
  EXPECT_EQ(std::memcmp(hand_classic.data(), &classic, sizeof(classic)), 0);

  canfd_frame fd{};
  fd.can_id = 0x7FF;
  fd.len = 20;
  fd.flags = CANFD_BRS | CANFD_ESI;
  const std::vector<std::uint8_t> payload = counting_bytes(20, 7);
  std::memcpy(fd.data, payload.data(), payload.size());
  const std::vector<std::uint8_t> hand_fd = fd_bytes(0x7FF, 20, 0x03, payload);
  ASSERT_EQ(hand_fd.size(), sizeof(fd));
  EXPECT_EQ(std::memcmp(hand_fd.data(), &fd, sizeof(fd)), 0);
}

TEST(SocketCanSourceFd, ClassicStandardFrame) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(2));
  pair.send(classic_bytes(0x123, 3, {0xDE, 0xAD, 0xBE}));

  const Collected got = receive_n(source, 1);
  ASSERT_EQ(got.frames.size(), 1u);
  const can::CanFrame& f = got.frames[0];
  EXPECT_EQ(f.id, 0x123u);
  EXPECT_EQ(f.flags, 0);
  EXPECT_EQ(f.len, 3);
  EXPECT_EQ(f.raw_dlc, 0);
  EXPECT_EQ(f.bus, 2);
  EXPECT_EQ(f.data[0], 0xDE);
  EXPECT_EQ(f.data[1], 0xAD);
  EXPECT_EQ(f.data[2], 0xBE);
  EXPECT_EQ(f.data[3], 0);
  EXPECT_EQ(source.counters().frames, 1u);
  EXPECT_EQ(source.counters().fd_frames, 0u);
}

TEST(SocketCanSourceFd, ExtendedIdKeepsAll29Bits) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  pair.send(classic_bytes(kEffFlag | 0x18DAF110, 8, {1, 2, 3, 4, 5, 6, 7, 8}));
  // Bits 11..28 set in a standard frame's id word are not part of the 11-bit id.
  pair.send(classic_bytes(0x1FFFF800 | 0x7AB, 1, {9}));

  const Collected got = receive_n(source, 2);
  ASSERT_EQ(got.frames.size(), 2u);
  EXPECT_EQ(got.frames[0].id, 0x18DAF110u);
  EXPECT_EQ(got.frames[0].flags, can::kExtendedId);
  EXPECT_EQ(got.frames[0].len, 8);
  EXPECT_EQ(got.frames[0].data[7], 8);
  EXPECT_EQ(got.frames[1].id, 0x7ABu);
  EXPECT_FALSE(got.frames[1].extended());
}

TEST(SocketCanSourceFd, RemoteFramesKeepTheRequestedLengthAndNoData) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  // Data bytes in a remote frame are not part of it; a sender's junk must not come through.
  pair.send(classic_bytes(kRtrFlag | 0x321, 4, {0xAA, 0xAA, 0xAA, 0xAA}));
  pair.send(classic_bytes(kEffFlag | kRtrFlag | 0x1234567, 0, {}));

  const Collected got = receive_n(source, 2);
  ASSERT_EQ(got.frames.size(), 2u);
  EXPECT_EQ(got.frames[0].id, 0x321u);
  EXPECT_EQ(got.frames[0].flags, can::kRemote);
  EXPECT_EQ(got.frames[0].len, 4);
  EXPECT_EQ(got.frames[0].data[0], 0);
  EXPECT_EQ(got.frames[1].id, 0x1234567u);
  EXPECT_EQ(got.frames[1].flags, can::kRemote | can::kExtendedId);
  EXPECT_EQ(got.frames[1].len, 0);
}

TEST(SocketCanSourceFd, RawDlcOnlyForFullFramesWithDlc9To15) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  pair.send(classic_bytes(0x100, 8, {1, 2, 3, 4, 5, 6, 7, 8}, 12));
  pair.send(classic_bytes(0x101, 8, {1, 2, 3, 4, 5, 6, 7, 8}, 5));  // not above 8: ignored
  pair.send(classic_bytes(0x102, 7, {1, 2, 3, 4, 5, 6, 7}, 12));    // not a full frame: ignored

  const Collected got = receive_n(source, 3);
  ASSERT_EQ(got.frames.size(), 3u);
  EXPECT_EQ(got.frames[0].raw_dlc, 12);
  EXPECT_EQ(got.frames[0].len, 8);
  EXPECT_EQ(got.frames[1].raw_dlc, 0);
  EXPECT_EQ(got.frames[2].raw_dlc, 0);
  EXPECT_EQ(got.frames[2].len, 7);
}

TEST(SocketCanSourceFd, FdFramesWithBitRateSwitchAndErrorStateIndicator) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(1));
  const std::vector<std::uint8_t> payload = counting_bytes(64, 3);
  // flags 0x07: CANFD_BRS | CANFD_ESI | CANFD_FDF (newer kernels mark every FD frame with FDF).
  pair.send(fd_bytes(kEffFlag | 0x18FF1234, 64, 0x07, payload));
  pair.send(fd_bytes(0x55, 12, 0x00, std::span(payload).first(12)));
  // An RTR bit on an FD frame means nothing.
  pair.send(fd_bytes(kRtrFlag | 0x56, 2, 0x01, std::span(payload).first(2)));

  const Collected got = receive_n(source, 3);
  ASSERT_EQ(got.frames.size(), 3u);
  const can::CanFrame& brs_esi = got.frames[0];
  EXPECT_EQ(brs_esi.id, 0x18FF1234u);
  EXPECT_EQ(brs_esi.flags,
            can::kFd | can::kExtendedId | can::kBitRateSwitch | can::kErrorStateIndicator);
  EXPECT_EQ(brs_esi.len, 64);
  EXPECT_EQ(brs_esi.bus, 1);
  EXPECT_TRUE(std::equal(payload.begin(), payload.end(), brs_esi.data.begin()));

  EXPECT_EQ(got.frames[1].id, 0x55u);
  EXPECT_EQ(got.frames[1].flags, can::kFd);
  EXPECT_EQ(got.frames[1].len, 12);
  EXPECT_EQ(got.frames[1].data[11], payload[11]);
  EXPECT_EQ(got.frames[1].data[12], 0);

  EXPECT_EQ(got.frames[2].flags, can::kFd | can::kBitRateSwitch);
  EXPECT_FALSE(got.frames[2].remote());
  EXPECT_EQ(source.counters().fd_frames, 3u);
}

TEST(SocketCanSourceFd, WrongSizeReadsAreCountedAndSkipped) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  const std::vector<std::uint8_t> frame = fd_bytes(0x10, 8, 0, counting_bytes(8, 1));
  pair.send(std::span(frame).first(15));
  pair.send(std::span(frame).first(17));
  pair.send(std::span(frame).first(71));
  const std::vector<std::uint8_t> too_long(100, 0);  // arrives cut to 72 bytes, flagged MSG_TRUNC
  pair.send(too_long);
  pair.send(classic_bytes(0x11, 1, {0x42}));

  const Collected got = receive_n(source, 1);
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_EQ(got.frames[0].id, 0x11u);
  EXPECT_EQ(source.counters().wrong_size, 4u);
  EXPECT_EQ(source.counters().frames, 1u);
}

TEST(SocketCanSourceFd, LengthsBeyondTheFrameTypeAreCountedAndSkipped) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  std::vector<std::uint8_t> classic = classic_bytes(0x20, 8, {1, 2, 3, 4, 5, 6, 7, 8});
  classic[4] = 9;
  pair.send(classic);
  std::vector<std::uint8_t> fd = fd_bytes(0x21, 64, 0, counting_bytes(64, 1));
  fd[4] = 65;
  pair.send(fd);
  pair.send(classic_bytes(0x22, 0, {}));

  const Collected got = receive_n(source, 1);
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_EQ(got.frames[0].id, 0x22u);
  EXPECT_EQ(got.frames[0].len, 0);
  EXPECT_EQ(source.counters().bad_length, 2u);
}

TEST(SocketCanSourceFd, ErrorFramesReachTheCallerWithTheirClassBitsAndData) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(4));
  // What a driver sends on bus-off: class CAN_ERR_BUSOFF (0x040), 8 zero bytes.
  pair.send(classic_bytes(kErrFlag | 0x040, 8, {0, 0, 0, 0, 0, 0, 0, 0}));
  // Controller (0x004) + error counters (0x200): RX overflow 0x01, RX passive 0x10, TX passive
  // 0x20 in data[1]; TX errors 128 in data[6], RX errors 133 in data[7].
  pair.send(classic_bytes(kErrFlag | 0x204, 8, {0, 0x31, 0, 0, 0, 0, 0x80, 0x85}));
  // A data frame whose id equals the bus-off class bits: it must stay a data frame.
  pair.send(classic_bytes(0x040, 2, {0x12, 0x34}));

  const Collected got = receive_n(source, 3);
  ASSERT_EQ(got.frames.size(), 3u);
  const can::CanFrame& bus_off = got.frames[0];
  EXPECT_TRUE(bus_off.error());
  EXPECT_EQ(bus_off.id, 0x040u);  // without CAN_ERR_FLAG
  EXPECT_EQ(bus_off.flags, can::kError);
  EXPECT_EQ(bus_off.len, 8);
  EXPECT_EQ(bus_off.bus, 4);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(bus_off.data[i], 0) << i;

  const can::CanFrame& controller = got.frames[1];
  EXPECT_TRUE(controller.error());
  EXPECT_EQ(controller.id, 0x204u);
  EXPECT_EQ(controller.flags, can::kError);
  EXPECT_EQ(controller.len, 8);
  const std::array<std::uint8_t, 8> details{0, 0x31, 0, 0, 0, 0, 0x80, 0x85};
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(controller.data[i], details[i]) << i;

  const can::CanFrame& data = got.frames[2];
  EXPECT_FALSE(data.error());
  EXPECT_EQ(data.id, 0x040u);
  EXPECT_EQ(data.flags, 0);
  EXPECT_EQ(data.len, 2);
  EXPECT_EQ(data.data[0], 0x12);
  EXPECT_EQ(data.data[1], 0x34);

  EXPECT_EQ(source.counters().frames, 3u);
  EXPECT_EQ(source.counters().error_frames, 2u);
}

// The dispatcher counts error frames from either source, so a live one must look exactly like
// the same frame read from a candump log: the parser of those logs is the reference.
TEST(SocketCanSourceFd, ErrorFramesLookAsInACandumpLog) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  pair.send(classic_bytes(kErrFlag | 0x204, 8, {0, 0x31, 0, 0, 0, 0, 0x80, 0x85}));
  pair.send(classic_bytes(kErrFlag | 0x040, 8, {0, 0, 0, 0, 0, 0, 0, 0}));
  const Collected got = receive_n(source, 2);
  ASSERT_EQ(got.frames.size(), 2u);

  const char* const lines[] = {"(1.000000) can0 20000204#0031000000008085",
                               "(1.000000) can0 20000040#0000000000000000"};
  for (std::size_t k = 0; k < 2; ++k) {
    capture::CandumpLine logged;
    ASSERT_EQ(capture::parse_candump_line(lines[k], logged), capture::CandumpLineStatus::kFrame);
    const can::CanFrame& live = got.frames[k];
    EXPECT_EQ(live.id, logged.frame.id) << lines[k];
    EXPECT_EQ(live.flags, logged.frame.flags) << lines[k];
    EXPECT_EQ(live.len, logged.frame.len) << lines[k];
    EXPECT_EQ(live.raw_dlc, logged.frame.raw_dlc) << lines[k];
    EXPECT_EQ(live.data, logged.frame.data) << lines[k];
  }
}

// The kernel builds error frames as struct can_frame only; one in the CAN FD layout is skipped.
TEST(SocketCanSourceFd, ErrorFrameInTheFdLayoutIsSkipped) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  pair.send(fd_bytes(kErrFlag | 0x040, 8, 0, counting_bytes(8, 1)));
  pair.send(classic_bytes(0x11, 1, {0x42}));

  const Collected got = receive_n(source, 1);
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_EQ(got.frames[0].id, 0x11u);
  EXPECT_EQ(source.counters().wrong_size, 1u);
  EXPECT_EQ(source.counters().error_frames, 0u);
}

TEST(SocketCanSourceFd, KernelTimestampsWhenTheSocketHasThem) {
  FramePair pair;
  pair.enable_timestamps();
  SocketCanSource source(pair.reader, config_for_bus(0));
  const core::TimeNs before = realtime_now();
  for (std::uint8_t i = 0; i < 3; ++i) pair.send(classic_bytes(i, 1, {i}));
  const Collected got = receive_n(source, 3);
  const core::TimeNs after = realtime_now();

  ASSERT_EQ(got.frames.size(), 3u);
  for (const can::CanFrame& f : got.frames) {
    EXPECT_GE(f.time_ns, before);
    EXPECT_LE(f.time_ns, after);
  }
  EXPECT_LE(got.frames[0].time_ns, got.frames[2].time_ns);
  EXPECT_EQ(source.counters().without_kernel_timestamp, 0u);
}

TEST(SocketCanSourceFd, WithoutKernelTimestampsFramesAreStampedAtReadAndCounted) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  const core::TimeNs before = realtime_now();
  for (std::uint8_t i = 0; i < 3; ++i) pair.send(classic_bytes(i, 1, {i}));
  const Collected got = receive_n(source, 3);
  const core::TimeNs after = realtime_now();

  ASSERT_EQ(got.frames.size(), 3u);
  for (const can::CanFrame& f : got.frames) {
    EXPECT_GE(f.time_ns, before);
    EXPECT_LE(f.time_ns, after);
  }
  EXPECT_EQ(source.counters().without_kernel_timestamp, 3u);
}

TEST(SocketCanSourceFd, BatchesStopAtTheOutputSizeAndAtKMaxCanBatch) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  constexpr std::size_t kSent = kMaxCanBatch + 11;
  for (std::size_t i = 0; i < kSent; ++i) {
    pair.send(classic_bytes(static_cast<std::uint32_t>(i), 0, {}));
  }

  std::vector<can::CanFrame> out(kMaxCanBatch + 50);
  CanReceiveResult result = source.receive_batch(std::span(out).first(5), 1000);
  ASSERT_EQ(result.status, CanReceiveStatus::kOk);
  ASSERT_EQ(result.count, 5);
  EXPECT_EQ(out[4].id, 4u);
  result = source.receive_batch(out, 1000);
  ASSERT_EQ(result.status, CanReceiveStatus::kOk);
  ASSERT_EQ(result.count, static_cast<int>(kMaxCanBatch));
  EXPECT_EQ(out[0].id, 5u);
  EXPECT_EQ(out[kMaxCanBatch - 1].id, kMaxCanBatch + 4);
  result = source.receive_batch(out, 1000);
  ASSERT_EQ(result.count, 6);
  EXPECT_EQ(out[5].id, kSent - 1);
  EXPECT_EQ(source.counters().batches, 3u);
  EXPECT_EQ(source.counters().frames, kSent);
}

// The kernel's drop count (SO_RXQ_OVFL) needs a socket that reports it; a unix socket does not, a
// UDP socket on loopback carrying the same frame bytes does.
TEST(SocketCanSourceFd, KernelDropsOnAFullBufferAreCounted) {
  const int receiver = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(receiver, 0);
  const int on = 1;
  ASSERT_EQ(::setsockopt(receiver, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof(on)), 0);
  const int smallest = 1;  // the kernel raises it to its minimum: a handful of datagrams
  ASSERT_EQ(::setsockopt(receiver, SOL_SOCKET, SO_RCVBUF, &smallest, sizeof(smallest)), 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(receiver, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0);
  socklen_t size = sizeof(address);
  ASSERT_EQ(::getsockname(receiver, reinterpret_cast<sockaddr*>(&address), &size), 0);
  const int sender = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_EQ(::connect(sender, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0);
  SocketCanSource source(receiver, config_for_bus(0));

  constexpr std::size_t kSent = 200;
  for (std::size_t i = 0; i < kSent; ++i) {
    const std::vector<std::uint8_t> frame = classic_bytes(static_cast<std::uint32_t>(i), 0, {});
    ASSERT_EQ(::send(sender, frame.data(), frame.size(), 0), 16);
  }
  std::vector<can::CanFrame> out(kMaxCanBatch);
  std::size_t queued = 0;
  // Until 100 ms pass without a frame: loopback delivery may lag behind send() under load.
  for (CanReceiveResult r = source.receive_batch(out, 100); r.status == CanReceiveStatus::kOk;
       r = source.receive_batch(out, 100)) {
    queued += static_cast<std::size_t>(r.count);
  }
  ASSERT_LT(queued, kSent);
  EXPECT_EQ(source.counters().kernel_dropped, 0u);  // these frames were queued before the drops

  const std::vector<std::uint8_t> later = classic_bytes(0x7FF, 0, {});
  ASSERT_EQ(::send(sender, later.data(), later.size(), 0), 16);
  const Collected got = receive_n(source, 1);
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_EQ(got.frames[0].id, 0x7FFu);
  EXPECT_EQ(source.counters().kernel_dropped, kSent - queued);
  ::close(sender);
}

TEST(SocketCanSourceFd, TimeoutWaitsAboutAsLongAsAsked) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  std::vector<can::CanFrame> out(4);

  const core::TimeNs start = test_support::monotonic_now();
  const CanReceiveResult waited = source.receive_batch(out, 30);
  const core::TimeNs elapsed = test_support::monotonic_now() - start;
  EXPECT_EQ(waited.status, CanReceiveStatus::kTimeout);
  EXPECT_GE(elapsed, 29 * core::kNsPerMs);
  EXPECT_LT(elapsed, 1000 * core::kNsPerMs);

  EXPECT_EQ(source.receive_batch(out, 0).status, CanReceiveStatus::kTimeout);
  EXPECT_EQ(source.counters().timeouts, 2u);
}

TEST(SocketCanSourceFd, EmptyOutputReadsNothing) {
  FramePair pair;
  SocketCanSource source(pair.reader, config_for_bus(0));
  pair.send(classic_bytes(0x1, 0, {}));
  const CanReceiveResult result = source.receive_batch({}, 1000);
  EXPECT_EQ(result.status, CanReceiveStatus::kOk);
  EXPECT_EQ(result.count, 0);
  EXPECT_EQ(receive_n(source, 1).frames.size(), 1u);  // still queued
}

TEST(SocketCanSourceFd, AdoptedDescriptorInfoAndOwnership) {
  FramePair pair;
  const int fd = pair.reader;
  {
    SocketCanSource source(fd, config_for_bus(0));
    EXPECT_EQ(source.fd(), fd);
    EXPECT_FALSE(source.interface_down());
    EXPECT_EQ(source.info().interface_index, 0);
    EXPECT_GT(source.info().effective_receive_buffer_bytes, 0);
  }
  errno = 0;
  EXPECT_EQ(::fcntl(fd, F_GETFD), -1);  // closed with the source
  EXPECT_EQ(errno, EBADF);
}

TEST(SocketCanSourceFd, MovedToSourceReadsAndMovedFromReportsBadSocket) {
  FramePair pair;
  SocketCanSource first(pair.reader, config_for_bus(3));
  SocketCanSource second = std::move(first);
  pair.send(classic_bytes(0x7, 1, {7}));

  std::vector<can::CanFrame> out(2);
  const CanReceiveResult moved_from =
      first.receive_batch(out, 0);  // NOLINT(bugprone-use-after-move)
  EXPECT_EQ(moved_from.status, CanReceiveStatus::kError);
  EXPECT_EQ(moved_from.error_number, EBADF);

  const Collected got = receive_n(second, 1);
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_EQ(got.frames[0].bus, 3);

  FramePair other;
  SocketCanSource third(other.reader, config_for_bus(4));
  third = std::move(second);
  EXPECT_EQ(third.fd(), pair.reader);
  pair.send(classic_bytes(0x8, 0, {}));
  ASSERT_EQ(receive_n(third, 1).frames.size(), 1u);
  errno = 0;
  EXPECT_EQ(::fcntl(other.reader, F_GETFD), -1);  // the replaced socket was closed
}

}  // namespace
}  // namespace lrodom::drivers::io
