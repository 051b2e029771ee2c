// udp_receive_probe: receives on one or more UDP ports through UdpSocketSource and prints what
// arrived, for scripts that feed it (veth_replay_test.sh). Output, one line per (port, length):
//
//   port=2368 length=1206 count=84
//   total=100 truncated=0 without_kernel_timestamp=0 errors=0
//
// It stops once no datagram has arrived for --idle-ms after the first one, or after --max-ms.

#include <poll.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "drivers/io/udp_socket_source.hpp"

namespace {

using lrodom::drivers::io::kMaxBatch;
using lrodom::drivers::io::ReceivedDatagram;
using lrodom::drivers::io::ReceiveResult;
using lrodom::drivers::io::ReceiveStatus;
using lrodom::drivers::io::to_string;
using lrodom::drivers::io::UdpOpenResult;
using lrodom::drivers::io::UdpSocketSource;
using lrodom::drivers::io::UdpSourceConfig;
using Clock = std::chrono::steady_clock;

constexpr std::string_view kUsage =
    "usage: udp_receive_probe --port N [--port N ...] [--bind ADDRESS] [--idle-ms N]\n"
    "                         [--max-ms N] [--ready-file PATH]\n"
    "  Writes \"ready\" to PATH once every port is bound.\n";

struct Options {
  std::vector<std::uint16_t> ports;
  std::string bind_address = "0.0.0.0";
  long idle_ms = 1000;
  long max_ms = 20000;
  std::string ready_file;
};

std::optional<long> parse_number(const char* text, long low, long high) {
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || *end != '\0' || value < low || value > high) return std::nullopt;
  return value;
}

std::optional<Options> parse_options(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view flag = argv[i];
    if (i + 1 >= argc) return std::nullopt;
    const char* value = argv[++i];
    if (flag == "--port") {
      const std::optional<long> port = parse_number(value, 1, 65535);
      if (!port) return std::nullopt;
      options.ports.push_back(static_cast<std::uint16_t>(*port));
    } else if (flag == "--bind") {
      options.bind_address = value;
    } else if (flag == "--idle-ms" || flag == "--max-ms") {
      const std::optional<long> ms = parse_number(value, 1, 3'600'000);
      if (!ms) return std::nullopt;
      if (flag == "--idle-ms") {
        options.idle_ms = *ms;
      } else {
        options.max_ms = *ms;
      }
    } else if (flag == "--ready-file") {
      options.ready_file = value;
    } else {
      return std::nullopt;
    }
  }
  if (options.ports.empty()) return std::nullopt;
  return options;
}

// Written under a temporary name and renamed, so a reader never sees a partial file.
bool announce_ready(const std::string& path) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream file(temporary);
    file << "ready\n";
    if (!file.flush()) return false;
  }
  return std::rename(temporary.c_str(), path.c_str()) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<Options> options = parse_options(argc, argv);
  if (!options) {
    std::cerr << kUsage;
    return 2;
  }

  std::vector<UdpSocketSource> sources;
  std::vector<pollfd> waiters;
  for (const std::uint16_t port : options->ports) {
    UdpSourceConfig config;
    config.bind_address = options->bind_address;
    config.port = port;
    UdpOpenResult opened = UdpSocketSource::open(config);
    if (!opened.source) {
      std::cerr << "udp_receive_probe: " << opened.error << "\n";
      return 1;
    }
    waiters.push_back(pollfd{opened.source->fd(), POLLIN, 0});
    sources.push_back(std::move(*opened.source));
  }
  if (!options->ready_file.empty() && !announce_ready(options->ready_file)) {
    std::cerr << "udp_receive_probe: cannot write " << options->ready_file << "\n";
    return 1;
  }

  std::map<std::pair<std::uint16_t, std::uint16_t>, std::uint64_t> counts;  // (port, length)
  std::vector<ReceivedDatagram> batch(kMaxBatch);
  int exit_code = 0;
  const Clock::time_point start = Clock::now();
  std::optional<Clock::time_point> last_arrival;
  for (;;) {
    const Clock::time_point now = Clock::now();
    if (now - start > std::chrono::milliseconds(options->max_ms)) break;
    if (last_arrival && now - *last_arrival > std::chrono::milliseconds(options->idle_ms)) break;
    // The probe multiplexes its sockets itself, then lets each source read without waiting.
    if (::poll(waiters.data(), waiters.size(), 20) <= 0) continue;
    for (std::size_t i = 0; i < sources.size(); ++i) {
      if (waiters[i].revents == 0) continue;
      const ReceiveResult result = sources[i].receive_batch(batch, 0);
      if (result.status == ReceiveStatus::kError) {
        std::cerr << "udp_receive_probe: receive on port " << options->ports[i] << ": "
                  << to_string(result.status) << ": " << std::strerror(result.error_number) << "\n";
        exit_code = 1;
        break;
      }
      for (int k = 0; k < result.count; ++k) ++counts[{options->ports[i], batch[k].length}];
      if (result.count > 0) last_arrival = Clock::now();
    }
    if (exit_code != 0) break;
  }

  std::uint64_t total = 0;
  std::uint64_t truncated = 0;
  std::uint64_t without_kernel_timestamp = 0;
  std::uint64_t errors = 0;
  for (const auto& [key, count] : counts) {
    std::cout << "port=" << key.first << " length=" << key.second << " count=" << count << "\n";
  }
  for (const UdpSocketSource& source : sources) {
    total += source.counters().datagrams;
    truncated += source.counters().truncated;
    without_kernel_timestamp += source.counters().without_kernel_timestamp;
    errors += source.counters().errors_out_of_memory + source.counters().errors_bad_socket +
              source.counters().errors_other;
  }
  std::cout << "total=" << total << " truncated=" << truncated
            << " without_kernel_timestamp=" << without_kernel_timestamp << " errors=" << errors
            << std::endl;
  return exit_code;
}
