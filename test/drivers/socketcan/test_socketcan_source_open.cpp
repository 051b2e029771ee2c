// SocketCanSource::open: config checks and the messages of failed steps.

#include <gtest/gtest.h>

#include <cerrno>
#include <functional>
#include <string>
#include <system_error>
#include <vector>

#include "can_availability.hpp"
#include "drivers/io/socketcan_source.hpp"

namespace lrodom::drivers::io {
namespace {

std::string open_error(const SocketCanSourceConfig& config) {
  SocketCanOpenResult result = SocketCanSource::open(config);
  EXPECT_EQ(result.source.has_value(), result.error.empty());
  return result.error;
}

TEST(SocketCanSourceOpen, WithoutAfCanTheErrorNamesTheInterfaceAndTheStep) {
  const int socket_errno = test_support::can_socket_errno();
  if (socket_errno == 0) GTEST_SKIP() << "AF_CAN works here, so socket(AF_CAN) cannot fail";

  SocketCanSourceConfig config;
  config.interface_name = "can0";
  EXPECT_EQ(open_error(config),
            "can0: socket(AF_CAN) failed: " + std::generic_category().message(socket_errno));
  if (socket_errno == EAFNOSUPPORT) {
    EXPECT_EQ(open_error(config),
              "can0: socket(AF_CAN) failed: Address family not supported by protocol");
  }
}

TEST(SocketCanSourceOpen, AMissingInterfaceIsNamed) {
  const int socket_errno = test_support::can_socket_errno();
  if (socket_errno != 0) {
    GTEST_SKIP() << "AF_CAN not supported by this kernel (socket: "
                 << std::generic_category().message(socket_errno) << ")";
  }
  SocketCanSourceConfig config;
  config.interface_name = "lrodomnone0";
  EXPECT_EQ(open_error(config), "lrodomnone0: ioctl SIOCGIFINDEX failed: No such device");
}

TEST(SocketCanSourceOpen, ConfigErrorsNameTheKeyAndTheValue) {
  struct Case {
    std::function<void(SocketCanSourceConfig&)> change;
    std::string error;
  };
  const std::vector<Case> cases{
      {[](SocketCanSourceConfig& c) { c.interface_name = ""; },
       "socketcan: interface_name '' is not 1..15 characters"},
      {[](SocketCanSourceConfig& c) { c.interface_name = "a_sixteen_chars_"; },
       "a_sixteen_chars_: interface_name 'a_sixteen_chars_' is not 1..15 characters"},
      {[](SocketCanSourceConfig& c) { c.filters.resize(513); },
       "can0: filters: 513 entries, the kernel takes 512 at most"},
      {[](SocketCanSourceConfig& c) {
         c.filters = {{0x100, 0x7FF, false}, {0x800, 0x7FF, false}};
       },
       "can0: filters[1].id 0x800 does not fit 11 bits (set extended for 29-bit ids)"},
      {[](SocketCanSourceConfig& c) {
         c.filters = {{0x100, 0xFFF, false}};
       },
       "can0: filters[0].mask 0xFFF does not fit 11 bits (set extended for 29-bit ids)"},
      {[](SocketCanSourceConfig& c) {
         c.filters = {{0x20000000, 0x1FFFFFFF, true}};
       },
       "can0: filters[0].id 0x20000000 does not fit 29 bits"},
      {[](SocketCanSourceConfig& c) { c.error_classes = 0x400; },
       "can0: error_classes 0x400 has bits outside 0x3FF"},
      {[](SocketCanSourceConfig& c) { c.receive_buffer_bytes = -1; },
       "can0: receive_buffer_bytes -1 is negative (0 keeps the kernel default)"},
      {[](SocketCanSourceConfig& c) { c.reopen_initial_delay_ms = 0; },
       "can0: reopen_initial_delay_ms 0 is not positive"},
      {[](SocketCanSourceConfig& c) { c.reopen_max_delay_ms = 99; },
       "can0: reopen_max_delay_ms 99 is below reopen_initial_delay_ms 100"},
  };
  for (const Case& c : cases) {
    SocketCanSourceConfig config;
    config.interface_name = "can0";
    c.change(config);
    EXPECT_EQ(open_error(config), c.error);
  }
}

TEST(SocketCanSourceOpen, FailureMessages) {
  CanSocketAttempt down;
  down.failed_step = CanOpenStep::kInterfaceDown;
  down.error_number = ENETDOWN;
  EXPECT_EQ(describe_open_failure("can1", down), "can1: interface is down");

  CanSocketAttempt filter;
  filter.failed_step = CanOpenStep::kFilter;
  filter.error_number = EINVAL;
  EXPECT_EQ(describe_open_failure("can1", filter),
            "can1: setsockopt CAN_RAW_FILTER failed: Invalid argument");

  EXPECT_EQ(to_string(CanReceiveStatus::kInterfaceDown), "interface down");
  EXPECT_EQ(to_string(CanOpenStep::kBind), "bind");
}

}  // namespace
}  // namespace lrodom::drivers::io
