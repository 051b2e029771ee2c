// SocketCanSource on a real CAN_RAW socket: a vcan interface made for the test. Needs AF_CAN, root
// and the vcan module; skips, saying which is missing, where they are not all there.

#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include "can_availability.hpp"
#include "drivers/io/socketcan_source.hpp"
#include "socketcan_test_support.hpp"

namespace lrodom::drivers::io {
namespace {

// A vcan interface named after this process, so that parallel test runs do not meet; deleted
// again at the end. skip_reason() says why there is none.
class VcanInterface {
 public:
  VcanInterface() : name_("lrodomvcan" + std::to_string(::getpid() % 100000)) {
    if (const int socket_errno = test_support::can_socket_errno(); socket_errno != 0) {
      skip_reason_ = "AF_CAN not supported by this kernel (socket: " +
                     std::generic_category().message(socket_errno) + ")";
    } else if (::geteuid() != 0) {
      skip_reason_ = "creating a vcan interface needs root";
    } else if (!create()) {
      skip_reason_ = "cannot create a vcan interface ('ip link add dev " + name_ +
                     " type vcan' failed: no iproute2, or no vcan module?)";
    }
  }
  VcanInterface(const VcanInterface&) = delete;
  VcanInterface& operator=(const VcanInterface&) = delete;
  ~VcanInterface() {
    if (skip_reason_.empty()) ip("link del dev " + name_);
  }

  const std::string& name() const { return name_; }
  const std::string& skip_reason() const { return skip_reason_; }

  // An MTU of 72 lets the interface carry CAN FD frames.
  bool create() const {
    return ip("link add dev " + name_ + " type vcan") && ip("link set dev " + name_ + " mtu 72") &&
           set_up(true);
  }
  bool set_up(bool up) const { return ip("link set dev " + name_ + (up ? " up" : " down")); }
  bool remove() const { return ip("link del dev " + name_); }

 private:
  static bool ip(const std::string& arguments) {
    return std::system(("ip " + arguments + " >/dev/null 2>&1").c_str()) == 0;
  }

  std::string name_;
  std::string skip_reason_;
};

// A plain CAN_RAW socket on the interface, as another node on the bus would use.
class CanSender {
 public:
  explicit CanSender(const std::string& interface_name)
      : fd_(::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW)) {
    EXPECT_GE(fd_, 0);
    const int on = 1;
    EXPECT_EQ(::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof(on)), 0);
    sockaddr_can address{};
    address.can_family = AF_CAN;
    address.can_ifindex = static_cast<int>(::if_nametoindex(interface_name.c_str()));
    EXPECT_NE(address.can_ifindex, 0);
    EXPECT_EQ(::bind(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)), 0);
  }
  CanSender(const CanSender&) = delete;
  CanSender& operator=(const CanSender&) = delete;
  ~CanSender() { ::close(fd_); }

  void send(std::uint32_t can_id, std::vector<std::uint8_t> data) const {
    can_frame frame{};
    frame.can_id = can_id;
    frame.len = static_cast<std::uint8_t>(data.size());
    std::copy(data.begin(), data.end(), frame.data);
    EXPECT_EQ(::write(fd_, &frame, sizeof(frame)), static_cast<ssize_t>(sizeof(frame)));
  }
  void send_fd(std::uint32_t can_id, std::uint8_t flags, std::vector<std::uint8_t> data) const {
    canfd_frame frame{};
    frame.can_id = can_id;
    frame.flags = flags;
    frame.len = static_cast<std::uint8_t>(data.size());
    std::copy(data.begin(), data.end(), frame.data);
    EXPECT_EQ(::write(fd_, &frame, sizeof(frame)), static_cast<ssize_t>(sizeof(frame)));
  }

 private:
  int fd_;
};

// Calls receive_batch until done(result) or five seconds passed; false on giving up.
bool receive_until(SocketCanSource& source,
                   const std::function<bool(const CanReceiveResult&)>& done) {
  std::vector<can::CanFrame> out(kMaxCanBatch);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (std::chrono::steady_clock::now() < give_up) {
    if (done(source.receive_batch(out, 50))) return true;
  }
  return false;
}

SocketCanSourceConfig vcan_config(const VcanInterface& vcan) {
  SocketCanSourceConfig config;
  config.interface_name = vcan.name();
  config.reopen_initial_delay_ms = 20;
  config.reopen_max_delay_ms = 100;
  return config;
}

TEST(SocketCanSourceVcan, FiltersFdFramesAndErrorFramesThroughTheKernel) {
  const VcanInterface vcan;
  if (!vcan.skip_reason().empty()) GTEST_SKIP() << vcan.skip_reason();

  SocketCanSourceConfig config = vcan_config(vcan);
  config.bus = 5;
  config.filters = {{0x100, 0x7F0, false}, {0x18FF0000, 0x1FFF0000, true}};
  SocketCanOpenResult opened = SocketCanSource::open(config);
  ASSERT_TRUE(opened.source.has_value()) << opened.error;
  SocketCanSource& source = *opened.source;
  EXPECT_EQ(source.info().interface_index, static_cast<int>(::if_nametoindex(vcan.name().c_str())));

  const CanSender sender(vcan.name());
  sender.send(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0});
  sender.send(0x123, {0xFF});                              // no filter takes it
  sender.send(0x105, {1, 2});                              // first filter
  sender.send(CAN_EFF_FLAG | 0x105, {3});                  // extended: the first filter is not
  sender.send_fd(CAN_EFF_FLAG | 0x18FF1234, CANFD_BRS,     // second filter, CAN FD
                 {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11});  // for standard ids
  sender.send(CAN_RTR_FLAG | 0x10A, {});                   // first filter, remote

  const test_support::Collected got = test_support::receive_n(source, 4);
  ASSERT_EQ(got.frames.size(), 4u);
  EXPECT_EQ(got.frames[0].id, static_cast<std::uint32_t>(CAN_ERR_BUSOFF));
  EXPECT_EQ(got.frames[0].flags, can::kError);
  EXPECT_EQ(got.frames[0].len, 8);
  EXPECT_EQ(got.frames[0].bus, 5);
  EXPECT_EQ(got.frames[1].id, 0x105u);
  EXPECT_EQ(got.frames[1].flags, 0);
  EXPECT_EQ(got.frames[1].data[1], 2);
  EXPECT_EQ(got.frames[1].bus, 5);
  EXPECT_EQ(got.frames[2].id, 0x18FF1234u);
  EXPECT_EQ(got.frames[2].flags, can::kExtendedId | can::kFd | can::kBitRateSwitch);
  EXPECT_EQ(got.frames[2].len, 12);
  EXPECT_EQ(got.frames[2].data[11], 11);
  EXPECT_EQ(got.frames[3].id, 0x10Au);
  EXPECT_EQ(got.frames[3].flags, can::kRemote);
  EXPECT_EQ(source.counters().error_frames, 1u);
  EXPECT_EQ(source.counters().without_kernel_timestamp, 0u);
  EXPECT_EQ(source.counters().wrong_size, 0u);
  EXPECT_EQ(source.counters().kernel_dropped, 0u);
}

TEST(SocketCanSourceVcan, InterfaceDownIsWaitedOutAndReopened) {
  const VcanInterface vcan;
  if (!vcan.skip_reason().empty()) GTEST_SKIP() << vcan.skip_reason();
  SocketCanOpenResult opened = SocketCanSource::open(vcan_config(vcan));
  ASSERT_TRUE(opened.source.has_value()) << opened.error;
  SocketCanSource& source = *opened.source;

  ASSERT_TRUE(vcan.set_up(false));
  ASSERT_TRUE(receive_until(source, [](const CanReceiveResult& r) {
    return r.status == CanReceiveStatus::kInterfaceDown;
  }));
  EXPECT_EQ(source.counters().closed_on_enetdown, 1u);
  // Attempts made while the interface is down find it down.
  ASSERT_TRUE(receive_until(source, [&source](const CanReceiveResult& r) {
    EXPECT_EQ(r.status, CanReceiveStatus::kInterfaceDown);
    return source.counters().reopen_attempts >= 2;
  }));
  EXPECT_EQ(source.last_reopen_failure().failed_step, CanOpenStep::kInterfaceDown);

  ASSERT_TRUE(vcan.set_up(true));
  ASSERT_TRUE(receive_until(
      source, [&source](const CanReceiveResult&) { return !source.interface_down(); }));
  const CanSender sender(vcan.name());
  sender.send(0x42, {0x42});
  const test_support::Collected got = test_support::receive_n(source, 1);
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_EQ(got.frames[0].id, 0x42u);
  EXPECT_EQ(source.counters().reopens, 1u);
}

TEST(SocketCanSourceVcan, ADeletedInterfaceIsReopenedWhenItComesBack) {
  const VcanInterface vcan;
  if (!vcan.skip_reason().empty()) GTEST_SKIP() << vcan.skip_reason();
  SocketCanOpenResult opened = SocketCanSource::open(vcan_config(vcan));
  ASSERT_TRUE(opened.source.has_value()) << opened.error;
  SocketCanSource& source = *opened.source;

  ASSERT_TRUE(vcan.remove());
  // Deleting an up interface takes it down first: either error may be read.
  ASSERT_TRUE(receive_until(source, [](const CanReceiveResult& r) {
    return r.status == CanReceiveStatus::kInterfaceDown;
  }));
  EXPECT_EQ(source.counters().closed_on_enetdown + source.counters().closed_on_enodev, 1u);
  ASSERT_TRUE(receive_until(source, [&source](const CanReceiveResult&) {
    return source.counters().reopen_attempts >= 1;
  }));
  EXPECT_EQ(source.last_reopen_failure().failed_step, CanOpenStep::kInterfaceIndex);
  EXPECT_EQ(source.last_reopen_failure().error_number, ENODEV);

  ASSERT_TRUE(vcan.create());
  ASSERT_TRUE(receive_until(
      source, [&source](const CanReceiveResult&) { return !source.interface_down(); }));
  const CanSender sender(vcan.name());
  sender.send(CAN_EFF_FLAG | 0x1234, {});
  const test_support::Collected got = test_support::receive_n(source, 1);
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_EQ(got.frames[0].id, 0x1234u);
  EXPECT_TRUE(got.frames[0].extended());
}

}  // namespace
}  // namespace lrodom::drivers::io
