// Opening a UdpSocketSource: error messages, port sharing, receive buffer size, multicast.

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <climits>
#include <cstring>
#include <fstream>
#include <string>

#include "drivers/io/udp_socket_source.hpp"
#include "udp_test_support.hpp"

namespace lrodom::drivers::io {
namespace {

using test_support::pattern;
using test_support::receive_n;
using test_support::UdpSender;

UdpSourceConfig loopback_config() {
  UdpSourceConfig config;
  config.bind_address = "127.0.0.1";
  return config;
}

TEST(UdpSocketSourceOpen, BindConflictWithoutReuseNamesEndpointAndStep) {
  UdpSourceConfig config = loopback_config();  // reuse_address is off by default
  const UdpOpenResult first = UdpSocketSource::open(config);
  ASSERT_TRUE(first.source) << first.error;
  config.port = first.source->info().local_port;

  const UdpOpenResult second = UdpSocketSource::open(config);
  EXPECT_FALSE(second.source);
  EXPECT_EQ(second.error, "udp 127.0.0.1:" + std::to_string(config.port) +
                              ": bind failed: Address already in use");
}

TEST(UdpSocketSourceOpen, ReuseLetsTwoReadersBindOnePort) {
  UdpSourceConfig config = loopback_config();
  config.reuse_address = true;
  const UdpOpenResult first = UdpSocketSource::open(config);
  ASSERT_TRUE(first.source) << first.error;
  config.port = first.source->info().local_port;
  const UdpOpenResult second = UdpSocketSource::open(config);
  ASSERT_TRUE(second.source) << second.error;
  EXPECT_EQ(second.source->info().local_port, config.port);
}

TEST(UdpSocketSourceOpen, BadConfigValuesAreNamed) {
  UdpSourceConfig config;
  config.port = 2368;
  config.bind_address = "192.168.1.300";
  EXPECT_EQ(UdpSocketSource::open(config).error,
            "udp 192.168.1.300:2368: bind_address is not an IPv4 address");

  config.bind_address = "0.0.0.0";
  config.multicast_group = "192.168.1.255";
  EXPECT_EQ(UdpSocketSource::open(config).error,
            "udp 0.0.0.0:2368: multicast_group 192.168.1.255 is not an IPv4 multicast address "
            "(224.0.0.0/4)");

  config.multicast_group = "239.1.2.3";
  config.multicast_interface_address = "eth0";
  EXPECT_EQ(UdpSocketSource::open(config).error,
            "udp 0.0.0.0:2368: multicast_interface_address eth0 is not an IPv4 address");

  config.multicast_group.clear();
  config.receive_buffer_bytes = -1;
  EXPECT_EQ(UdpSocketSource::open(config).error,
            "udp 0.0.0.0:2368: receive_buffer_bytes -1 is negative (0 keeps the kernel default)");
}

TEST(UdpSocketSourceOpen, ReceiveBufferIsReadBackAsTheKernelStoresIt) {
  UdpSourceConfig config = loopback_config();
  config.receive_buffer_bytes = 64 * 1024;  // below every default net.core.rmem_max
  const UdpOpenResult opened = UdpSocketSource::open(config);
  ASSERT_TRUE(opened.source) << opened.error;
  const UdpSocketInfo& info = opened.source->info();
  EXPECT_EQ(info.requested_receive_buffer_bytes, 64 * 1024);
  EXPECT_EQ(info.effective_receive_buffer_bytes, 2 * 64 * 1024);  // socket(7): doubled
  EXPECT_FALSE(info.receive_buffer_clamped);
  EXPECT_FALSE(info.receive_buffer_forced);
}

TEST(UdpSocketSourceOpen, ReceiveBufferAboveRmemMaxIsForcedOrReportedClamped) {
  std::ifstream sysctl("/proc/sys/net/core/rmem_max");
  long rmem_max = 0;
  if (!(sysctl >> rmem_max) || rmem_max <= 0 || rmem_max > INT_MAX / 4) {
    GTEST_SKIP() << "cannot read a usable net.core.rmem_max";
  }
  UdpSourceConfig config = loopback_config();
  config.receive_buffer_bytes = static_cast<int>(rmem_max) + 1024 * 1024;
  const UdpOpenResult opened = UdpSocketSource::open(config);
  ASSERT_TRUE(opened.source) << opened.error;
  const UdpSocketInfo& info = opened.source->info();

  if (info.receive_buffer_forced) {  // CAP_NET_ADMIN: SO_RCVBUFFORCE bypasses rmem_max
    EXPECT_EQ(info.effective_receive_buffer_bytes, 2 * config.receive_buffer_bytes);
    EXPECT_FALSE(info.receive_buffer_clamped);
  } else {
    EXPECT_EQ(info.effective_receive_buffer_bytes, 2 * rmem_max);
    EXPECT_TRUE(info.receive_buffer_clamped);
  }
}

TEST(UdpSocketSourceOpen, JoinsMulticastGroupOnLoopbackForTwoReaders) {
  UdpSourceConfig config;
  config.reuse_address = true;
  config.multicast_group = "239.255.23.68";
  config.multicast_interface_address = "127.0.0.1";
  UdpOpenResult first = UdpSocketSource::open(config);
  if (!first.source) GTEST_SKIP() << "the kernel refused the multicast join: " << first.error;
  config.port = first.source->info().local_port;
  UdpOpenResult second = UdpSocketSource::open(config);
  ASSERT_TRUE(second.source) << second.error;

  UdpSender sender;
  const in_addr loopback{htonl(INADDR_LOOPBACK)};
  ASSERT_EQ(::setsockopt(sender.fd(), IPPROTO_IP, IP_MULTICAST_IF, &loopback, sizeof(loopback)), 0);
  if (const int error = sender.send_to("239.255.23.68", config.port, pattern(200, 3)); error != 0) {
    GTEST_SKIP() << "cannot send to 239.255.23.68 via lo: " << std::strerror(error);
  }

  for (UdpOpenResult* reader : {&first, &second}) {
    const test_support::Collected got = receive_n(*reader->source, 1);
    ASSERT_EQ(got.datagrams.size(), 1u);
    EXPECT_EQ(got.datagrams[0].length, 200);
    EXPECT_EQ(got.datagrams[0].payload[0], 3);
  }
}

}  // namespace
}  // namespace lrodom::drivers::io
