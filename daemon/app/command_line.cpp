#include "daemon/app/command_line.hpp"

#include <charconv>
#include <stdexcept>

namespace lrodom::daemon {

const char* const kUsage =
    "usage: lrodomd --config FILE [--replay-pcap P --replay-candump L [--rate max|R]]\n"
    "               [--wait-for-readers N] [--tum-out F]\n"
    "               [--log-level trace|debug|info|warn|error] [--can-from-candump L]\n"
    "       lrodomd --check-config FILE\n"
    "\n"
    "Live, the LiDAR comes from UDP and the radar and the IMU from SocketCAN as FILE's sensors:\n"
    "section says. With --replay-pcap and --replay-candump the captures go through the same\n"
    "threads: --rate max (the default) as fast as the core goes, nothing dropped; --rate R at R\n"
    "times the recorded pace (1.0: as live); --wait-for-readers N starts it once N DDS readers of\n"
    "its topics (all together) have matched, so they miss nothing. --tum-out writes every pose\n"
    "as a TUM line, flushed. The poses go on DDS as the config's dds: section says.\n"
    "--can-from-candump L (live only): the CAN bus played from a candump log at its recorded pace,\n"
    "each frame stamped on arrival as SocketCAN would, for hosts without SocketCAN and for tests;\n"
    "the LiDAR stays live.\n"
    "SIGINT and SIGTERM stop it cleanly. Exit codes: 0 done, 64 bad usage, 66 a capture cannot be\n"
    "read, 69 a socket cannot be opened, 73 an output cannot be created, 78 a bad configuration.\n";

namespace {

std::uint32_t parse_readers(const std::string& text) {
  std::uint32_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc() || end != text.data() + text.size() || n < 1 || n > 64) {
    throw std::invalid_argument("--wait-for-readers: " + text + " is not a number in [1, 64]");
  }
  return n;
}

double parse_rate(const std::string& text) {
  if (text == "max") return 0.0;
  double r = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), r);
  if (ec != std::errc() || end != text.data() + text.size() || !(r >= 0.01 && r <= 1000.0)) {
    throw std::invalid_argument("--rate: " + text + " is not max or a number in [0.01, 1000]");
  }
  return r;
}

}  // namespace

CommandLine parse_command_line(const std::vector<std::string>& args) {
  CommandLine c;
  std::string pcap, candump;
  std::optional<double> rate;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      c.help = true;
      return c;
    }
    const auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      return args[++i];
    };
    if (a == "--config") {
      c.config_path = value();
    } else if (a == "--check-config") {
      c.config_path = value();
      c.check_only = true;
    } else if (a == "--replay-pcap") {
      pcap = value();
    } else if (a == "--replay-candump") {
      candump = value();
    } else if (a == "--rate") {
      rate = parse_rate(value());
    } else if (a == "--wait-for-readers") {
      c.wait_for_readers = parse_readers(value());
    } else if (a == "--can-from-candump") {
      c.can_from_candump = value();
    } else if (a == "--tum-out") {
      c.tum_out = value();
    } else if (a == "--log-level") {
      const std::string& level = value();
      for (const auto& n : kLogLevelNames) {
        if (level == n.name) c.log_level = n.value;
      }
      if (!c.log_level) throw std::invalid_argument("--log-level: " + level + " is not a level");
    } else {
      throw std::invalid_argument("unknown argument " + a);
    }
  }
  if (c.config_path.empty()) throw std::invalid_argument("--config FILE is required");
  if (pcap.empty() != candump.empty()) {
    throw std::invalid_argument("--replay-pcap and --replay-candump go together");
  }
  if (!pcap.empty()) c.replay = ReplayInputs{pcap, candump, rate.value_or(0.0)};
  if (rate && !c.replay) throw std::invalid_argument("--rate applies to a replay only");
  if (c.wait_for_readers > 0 && !c.replay) {
    throw std::invalid_argument("--wait-for-readers applies to a replay only");
  }
  if (!c.can_from_candump.empty() && c.replay) {
    throw std::invalid_argument("--can-from-candump is for a live run (a replay has its log)");
  }
  return c;
}

}  // namespace lrodom::daemon
