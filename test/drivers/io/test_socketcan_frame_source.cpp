// SocketCanFrameSource over several buses, through socketpairs carrying the kernel's can_frame
// bytes (this kernel has no AF_CAN): every frame comes out stamped with its own bus, a busy bus
// does not starve a quiet one, and a bus that is down does not hold up the others.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "drivers/io/can_frame_source.hpp"

namespace lrodom::drivers::io {
namespace {

struct Pair {
  int reader = -1;
  int writer = -1;
  Pair() {
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_SEQPACKET, 0, fds) != 0) throw std::runtime_error("socketpair");
    reader = fds[0];
    writer = fds[1];
  }
  ~Pair() { ::close(writer); }  // the reader belongs to the source it was handed to
  // A classic frame in the kernel's layout (linux/can.h): id, length, three pad bytes, data.
  void send(std::uint32_t id, std::uint8_t first_byte) const {
    std::array<std::uint8_t, 16> raw{};
    std::memcpy(raw.data(), &id, 4);
    raw[4] = 1;
    raw[8] = first_byte;
    ASSERT_EQ(::send(writer, raw.data(), raw.size(), 0), 16);
  }
};

SocketCanSourceConfig bus(std::uint8_t index, const char* name) {
  SocketCanSourceConfig c;
  c.interface_name = name;
  c.bus = index;
  c.reopen_initial_delay_ms = 10;
  c.reopen_max_delay_ms = 10;
  return c;
}

// Reads until `want` frames have come or 2 s have passed.
std::vector<can::CanFrame> read_frames(SocketCanFrameSource& source, std::size_t want,
                                       std::size_t batch = 64) {
  std::vector<can::CanFrame> got;
  std::vector<can::CanFrame> out(batch);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (got.size() < want && std::chrono::steady_clock::now() < until) {
    const CanSourceRead r = source.read(out, 50);
    got.insert(got.end(), out.begin(), out.begin() + r.count);
  }
  return got;
}

TEST(SocketCanFrameSource, TwoBusesAreReadTogetherEachFrameWithItsBus) {
  Pair radar_bus, imu_bus;
  std::vector<SocketCanSource> sources;
  sources.emplace_back(radar_bus.reader, bus(0, "can0"));
  sources.emplace_back(imu_bus.reader, bus(1, "can1"));
  SocketCanFrameSource source(std::move(sources));
  for (std::uint8_t i = 0; i < 3; ++i) radar_bus.send(0x400, i);
  for (std::uint8_t i = 0; i < 2; ++i) imu_bus.send(0x032, i);
  const std::vector<can::CanFrame> got = read_frames(source, 5);
  ASSERT_EQ(got.size(), 5u);
  std::size_t on_radar_bus = 0;
  for (const can::CanFrame& f : got) {
    EXPECT_EQ(f.bus, f.id == 0x400 ? 0 : 1) << std::hex << f.id;
    on_radar_bus += f.bus == 0;
  }
  EXPECT_EQ(on_radar_bus, 3u);
  CanSourceCounters counters;
  source.copy_counters(counters);
  ASSERT_TRUE(counters.sockets[0].has_value());
  ASSERT_TRUE(counters.sockets[1].has_value());
  EXPECT_EQ(counters.sockets[0]->frames, 3u);
  EXPECT_EQ(counters.sockets[1]->frames, 2u);
  EXPECT_FALSE(counters.sockets[2].has_value());
}

TEST(SocketCanFrameSource, BusyBusDoesNotStarveAQuietOne) {
  Pair busy, quiet;
  std::vector<SocketCanSource> sources;
  sources.emplace_back(busy.reader, bus(0, "can0"));
  sources.emplace_back(quiet.reader, bus(1, "can1"));
  SocketCanFrameSource source(std::move(sources));
  for (int i = 0; i < 40; ++i) busy.send(0x400, static_cast<std::uint8_t>(i));
  quiet.send(0x032, 7);
  // Batches of 4: the busy bus alone could fill ten of them; the quiet one is read second.
  std::vector<can::CanFrame> out(4);
  bool quiet_seen = false;
  for (int read = 0; read < 2 && !quiet_seen; ++read) {
    const CanSourceRead r = source.read(out, 50);
    for (int i = 0; i < r.count; ++i)
      quiet_seen = quiet_seen || out[static_cast<std::size_t>(i)].bus == 1;
  }
  EXPECT_TRUE(quiet_seen);
}

TEST(SocketCanFrameSource, BusThatIsDownDoesNotHoldUpTheOtherAndIsReopened) {
  Pair up;
  Pair later;  // what the down bus's socket will be once its interface is back
  int attempts = 0;
  bool interface_back = false;
  const CanSocketOpener opener = [&] {
    ++attempts;
    CanSocketAttempt a;
    if (interface_back) {
      a.fd = later.reader;
    } else {
      a.failed_step = CanOpenStep::kInterfaceIndex;
      a.error_number = ENODEV;
    }
    return a;
  };
  std::vector<SocketCanSource> sources;
  sources.emplace_back(up.reader, bus(0, "can0"));
  sources.emplace_back(-1, bus(1, "can1"), opener);
  SocketCanFrameSource source(std::move(sources));

  up.send(0x400, 1);
  // The first read brings it: the down bus's reopen attempt does not take the read's turn.
  std::vector<can::CanFrame> out(8);
  const CanSourceRead first = source.read(out, 50);
  ASSERT_EQ(first.count, 1);
  EXPECT_EQ(out[0].bus, 0);
  EXPECT_EQ(attempts, 1);

  interface_back = true;
  later.send(0x032, 2);
  const std::vector<can::CanFrame> got = read_frames(source, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].bus, 1);
  EXPECT_EQ(got[0].id, 0x032u);
  EXPECT_GE(attempts, 2);  // the first failed, a later one opened it
  CanSourceCounters counters;
  source.copy_counters(counters);
  EXPECT_EQ(counters.sockets[1]->reopens, 1u);
}

TEST(SocketCanFrameSource, TwoSocketsOnOneBusAreRefused) {
  Pair a, b;
  std::vector<SocketCanSource> sources;
  sources.emplace_back(a.reader, bus(0, "can0"));
  sources.emplace_back(b.reader, bus(0, "can1"));
  EXPECT_THROW(SocketCanFrameSource(std::move(sources)), std::invalid_argument);
}

}  // namespace
}  // namespace lrodom::drivers::io
