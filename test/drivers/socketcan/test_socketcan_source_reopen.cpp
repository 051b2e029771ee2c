// SocketCanSource losing its interface: ENETDOWN, ENODEV and ENXIO close the socket, reopening
// backs off, and no call blocks past its timeout. No socket a test can create fails with those
// errors, so this binary is linked with --wrap=recvmmsg and fails chosen calls here.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include "drivers/io/socketcan_source.hpp"
#include "socketcan_test_support.hpp"

namespace {
// The next recvmmsg on this fd fails with this errno. Set and read by the test thread only.
int fail_fd = -1;
int fail_errno = 0;
}  // namespace

extern "C" int __real_recvmmsg(int fd, mmsghdr* messages, unsigned int count, int flags,
                               timespec* timeout);

extern "C" int __wrap_recvmmsg(int fd, mmsghdr* messages, unsigned int count, int flags,
                               timespec* timeout) {
  if (fd >= 0 && fd == fail_fd) {
    fail_fd = -1;
    errno = fail_errno;
    return -1;
  }
  return __real_recvmmsg(fd, messages, count, flags, timeout);
}

namespace lrodom::drivers::io {
namespace {

using test_support::classic_bytes;
using test_support::FramePair;
using test_support::monotonic_now;

constexpr core::TimeNs kMs = core::kNsPerMs;

void fail_next_receive(int fd, int error_number) {
  fail_fd = fd;
  fail_errno = error_number;
}

SocketCanSourceConfig backoff_config(int initial_ms, int max_ms) {
  SocketCanSourceConfig config;
  config.interface_name = "lrodomtest0";
  config.reopen_initial_delay_ms = initial_ms;
  config.reopen_max_delay_ms = max_ms;
  return config;
}

bool is_closed(int fd) {
  errno = 0;
  return ::fcntl(fd, F_GETFD) == -1 && errno == EBADF;
}

// Hands out the readers of `pairs` one per call, or an ENODEV failure for the first `failures`
// calls; remembers when each call came.
struct ScriptedOpener {
  int failures = 0;
  std::vector<FramePair*> pairs;
  std::vector<core::TimeNs> calls;

  CanSocketOpener opener() {
    return [this] {
      calls.push_back(monotonic_now());
      CanSocketAttempt attempt;
      const std::size_t call = calls.size() - 1;
      if (call < static_cast<std::size_t>(failures) ||
          call - static_cast<std::size_t>(failures) >= pairs.size()) {
        attempt.failed_step = CanOpenStep::kInterfaceIndex;
        attempt.error_number = ENODEV;
        return attempt;
      }
      attempt.fd = pairs[call - static_cast<std::size_t>(failures)]->reader;
      return attempt;
    };
  }
};

TEST(SocketCanSourceReopen, NetworkDownClosesTheSocketAndReopensAfterTheInitialDelay) {
  FramePair first;
  FramePair second;
  ScriptedOpener script;
  script.pairs = {&second};
  SocketCanSource source(first.reader, backoff_config(100, 5000), script.opener());
  std::vector<can::CanFrame> out(8);

  first.send(classic_bytes(0x1, 0, {}));
  fail_next_receive(first.reader, ENETDOWN);
  const core::TimeNs down_at = monotonic_now();
  CanReceiveResult result = source.receive_batch(out, 1000);
  EXPECT_EQ(result.status, CanReceiveStatus::kInterfaceDown);
  EXPECT_EQ(result.error_number, ENETDOWN);
  EXPECT_TRUE(source.interface_down());
  EXPECT_EQ(source.fd(), -1);
  EXPECT_TRUE(is_closed(first.reader));
  EXPECT_EQ(source.counters().closed_on_enetdown, 1u);

  // Before the initial delay no attempt is made, and a short timeout is kept.
  result = source.receive_batch(out, 5);
  EXPECT_EQ(result.status, CanReceiveStatus::kInterfaceDown);
  EXPECT_EQ(result.error_number, ENETDOWN);
  EXPECT_TRUE(script.calls.empty());

  second.send(classic_bytes(0x2, 1, {0x22}));
  result = source.receive_batch(out, 1000);
  ASSERT_EQ(result.status, CanReceiveStatus::kOk);
  ASSERT_EQ(result.count, 1);
  EXPECT_EQ(out[0].id, 0x2u);
  ASSERT_EQ(script.calls.size(), 1u);
  EXPECT_GE(script.calls[0] - down_at, 100 * kMs);
  EXPECT_EQ(source.fd(), second.reader);
  EXPECT_EQ(source.counters().reopen_attempts, 1u);
  EXPECT_EQ(source.counters().reopens, 1u);
}

// Calls receive_batch until the source has reopened, expecting kInterfaceDown until then.
void receive_until_reopened(SocketCanSource& source) {
  std::vector<can::CanFrame> out(8);
  const std::uint64_t reopens = source.counters().reopens;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (source.counters().reopens == reopens && std::chrono::steady_clock::now() < give_up) {
    const CanReceiveResult result = source.receive_batch(out, 20);
    if (source.counters().reopens == reopens) {
      EXPECT_EQ(result.status, CanReceiveStatus::kInterfaceDown);
    }
  }
}

TEST(SocketCanSourceReopen, FailedAttemptsBackOffExponentiallyUpToTheCap) {
  FramePair pair;
  ScriptedOpener script;
  script.failures = 5;
  script.pairs = {&pair};
  // Starting without a socket: the first attempt comes at once.
  SocketCanSource source(-1, backoff_config(10, 40), script.opener());

  receive_until_reopened(source);
  ASSERT_EQ(script.calls.size(), 6u);
  const std::vector<core::TimeNs> delays{10 * kMs, 20 * kMs, 40 * kMs, 40 * kMs, 40 * kMs};
  for (std::size_t i = 0; i < delays.size(); ++i) {
    EXPECT_GE(script.calls[i + 1] - script.calls[i], delays[i]) << "attempt " << i + 1;
  }
  EXPECT_EQ(source.counters().reopen_attempts, 6u);
  EXPECT_EQ(source.counters().reopens, 1u);
  EXPECT_EQ(source.fd(), pair.reader);
  EXPECT_EQ(source.last_reopen_failure().failed_step, CanOpenStep::kInterfaceIndex);
  EXPECT_EQ(describe_open_failure("lrodomtest0", source.last_reopen_failure()),
            "lrodomtest0: ioctl SIOCGIFINDEX failed: No such device");
}

TEST(SocketCanSourceReopen, ASuccessResetsTheBackoff) {
  FramePair first;
  FramePair second;
  ScriptedOpener script;
  script.failures = 5;  // delays 10, 20, 40, 80, 160 ms; without a reset the next would be 320
  script.pairs = {&first, &second};
  SocketCanSource source(-1, backoff_config(10, 5000), script.opener());
  receive_until_reopened(source);
  ASSERT_EQ(script.calls.size(), 6u);

  std::vector<can::CanFrame> out(8);
  first.send(classic_bytes(0x3, 0, {}));
  fail_next_receive(first.reader, ENETDOWN);
  EXPECT_EQ(source.receive_batch(out, 1000).status, CanReceiveStatus::kInterfaceDown);
  const core::TimeNs down_at = monotonic_now();
  second.send(classic_bytes(0x4, 0, {}));
  const CanReceiveResult result = source.receive_batch(out, 2000);
  ASSERT_EQ(result.status, CanReceiveStatus::kOk);
  EXPECT_EQ(out[0].id, 0x4u);
  ASSERT_EQ(script.calls.size(), 7u);
  EXPECT_GE(script.calls[6] - down_at, 9 * kMs);
  EXPECT_LT(script.calls[6] - down_at, 250 * kMs);  // 10 ms expected; 320 ms without the reset
}

TEST(SocketCanSourceReopen, NeverBlocksPastTheTimeoutWhileDown) {
  FramePair pair;
  ScriptedOpener script;
  SocketCanSource source(pair.reader, backoff_config(5000, 5000), script.opener());
  std::vector<can::CanFrame> out(8);
  pair.send(classic_bytes(0x1, 0, {}));
  fail_next_receive(pair.reader, ENETDOWN);
  ASSERT_EQ(source.receive_batch(out, 0).status, CanReceiveStatus::kInterfaceDown);

  core::TimeNs start = monotonic_now();
  EXPECT_EQ(source.receive_batch(out, 50).status, CanReceiveStatus::kInterfaceDown);
  core::TimeNs elapsed = monotonic_now() - start;
  EXPECT_GE(elapsed, 49 * kMs);
  EXPECT_LT(elapsed, 1000 * kMs);

  start = monotonic_now();
  EXPECT_EQ(source.receive_batch(out, 0).status, CanReceiveStatus::kInterfaceDown);
  elapsed = monotonic_now() - start;
  EXPECT_LT(elapsed, 100 * kMs);
  EXPECT_TRUE(script.calls.empty());
}

TEST(SocketCanSourceReopen, AfterReopeningTheRestOfTheTimeoutIsWaitedForFrames) {
  FramePair first;
  FramePair second;
  ScriptedOpener script;
  script.pairs = {&second};
  SocketCanSource source(first.reader, backoff_config(20, 20), script.opener());
  std::vector<can::CanFrame> out(8);
  first.send(classic_bytes(0x1, 0, {}));
  fail_next_receive(first.reader, ENETDOWN);
  ASSERT_EQ(source.receive_batch(out, 0).status, CanReceiveStatus::kInterfaceDown);

  const core::TimeNs start = monotonic_now();
  const CanReceiveResult result = source.receive_batch(out, 150);
  const core::TimeNs elapsed = monotonic_now() - start;
  EXPECT_EQ(result.status, CanReceiveStatus::kTimeout);  // reopened, but nothing arrived
  EXPECT_EQ(script.calls.size(), 1u);
  EXPECT_GE(elapsed, 140 * kMs);
  EXPECT_LT(elapsed, 1000 * kMs);
}

TEST(SocketCanSourceReopen, NoDeviceAndNoSuchAddressCloseOtherErrorsDoNot) {
  FramePair first;
  FramePair second;
  FramePair third;
  ScriptedOpener script;
  script.pairs = {&second, &third};
  SocketCanSource source(first.reader, backoff_config(1, 1), script.opener());
  std::vector<can::CanFrame> out(8);

  first.send(classic_bytes(0x1, 0, {}));
  fail_next_receive(first.reader, ENODEV);
  CanReceiveResult result = source.receive_batch(out, 0);
  EXPECT_EQ(result.status, CanReceiveStatus::kInterfaceDown);
  EXPECT_EQ(result.error_number, ENODEV);
  EXPECT_EQ(source.counters().closed_on_enodev, 1u);

  second.send(classic_bytes(0x2, 0, {}));
  ASSERT_EQ(source.receive_batch(out, 1000).count, 1);
  fail_next_receive(second.reader, ENXIO);
  second.send(classic_bytes(0x3, 0, {}));
  result = source.receive_batch(out, 0);
  EXPECT_EQ(result.status, CanReceiveStatus::kInterfaceDown);
  EXPECT_EQ(result.error_number, ENXIO);
  EXPECT_EQ(source.counters().closed_on_enxio, 1u);

  third.send(classic_bytes(0x4, 0, {}));
  ASSERT_EQ(source.receive_batch(out, 1000).count, 1);
  fail_next_receive(third.reader, ENOMEM);
  third.send(classic_bytes(0x5, 0, {}));
  result = source.receive_batch(out, 0);
  EXPECT_EQ(result.status, CanReceiveStatus::kError);
  EXPECT_EQ(result.error_number, ENOMEM);
  EXPECT_EQ(source.counters().errors_out_of_memory, 1u);
  EXPECT_EQ(source.fd(), third.reader);  // still open: the frame is still there
  result = source.receive_batch(out, 1000);
  ASSERT_EQ(result.count, 1);
  EXPECT_EQ(out[0].id, 0x5u);
  EXPECT_EQ(source.counters().reopens, 2u);
  EXPECT_EQ(source.counters().closed_on_enetdown, 0u);
}

extern "C" void ignore_signal(int) {}

TEST(SocketCanSourceReopen, ASignalEndsTheWaitForTheNextAttempt) {
  struct sigaction action {};
  action.sa_handler = ignore_signal;  // no SA_RESTART, though sleeps are never restarted anyway
  struct sigaction previous {};
  ASSERT_EQ(::sigaction(SIGUSR1, &action, &previous), 0);

  ScriptedOpener script;
  SocketCanSource source(-1, backoff_config(5000, 5000), script.opener());
  std::vector<can::CanFrame> out(8);
  ASSERT_EQ(source.receive_batch(out, 0).status, CanReceiveStatus::kInterfaceDown);  // 1st try

  const pthread_t reader = ::pthread_self();
  std::thread signaller([reader] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    ::pthread_kill(reader, SIGUSR1);
  });
  const core::TimeNs start = monotonic_now();
  const CanReceiveResult result = source.receive_batch(out, 3000);
  const core::TimeNs elapsed = monotonic_now() - start;
  signaller.join();
  ::sigaction(SIGUSR1, &previous, nullptr);

  EXPECT_EQ(result.status, CanReceiveStatus::kInterrupted);
  EXPECT_LT(elapsed, 2500 * kMs);
  EXPECT_EQ(source.counters().interrupted, 1u);
  EXPECT_EQ(script.calls.size(), 1u);
}

}  // namespace
}  // namespace lrodom::drivers::io
