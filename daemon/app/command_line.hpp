#pragma once
// lrodomd's command line.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "daemon/config/runtime_config.hpp"
#include "daemon/runtime/runtime.hpp"

namespace lrodom::daemon {

struct CommandLine {
  std::string config_path;
  bool check_only = false;              // --check-config FILE: validate, say "ok", exit
  std::optional<ReplayInputs> replay;   // --replay-pcap and --replay-candump, with --rate
  std::string tum_out;                  // --tum-out F
  std::string can_from_candump;         // live: --can-from-candump L, the bus played from a log
  std::uint32_t wait_for_readers = 0;   // replay: --wait-for-readers N DDS readers first
  std::optional<LogLevel> log_level;    // --log-level, over the config's
  bool help = false;
};

// Throws std::invalid_argument with a message for the user on bad usage.
CommandLine parse_command_line(const std::vector<std::string>& args);

extern const char* const kUsage;

}  // namespace lrodom::daemon
