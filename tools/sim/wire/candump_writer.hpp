#pragma once
// Writes a can-utils `candump -l` log, one line per frame, as candump itself writes them:
//
//   (0001700000000.123456) can0 123#DEADBEEF
//
// seconds zero-padded to 10 digits, a 6-digit microsecond fraction (the frame's time truncated,
// as candump prints a timeval), the interface, then the frame: 3 upper-case hex id digits for a
// standard id, 8 for an extended one, '#', the data bytes; a remote frame is `R` with its
// requested length when not 0; an 8-byte frame with a raw DLC of 9..15 ends in `_<dlc>`.
// Streaming and deterministic like PcapWriter.

#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "drivers/can/can_frame.hpp"
#include "tools/sim/wire/output_file.hpp"

namespace lrodom::sim {

class CandumpWriter {
 public:
  // Creates (truncates) `path`. `interface` is the bus name on every line (1..15 characters of
  // [A-Za-z0-9_.-]). On failure returns nullopt and sets `error` to "<path>: <reason>".
  static std::optional<CandumpWriter> open(const std::string& path, std::string& error,
                                           std::string_view interface = "can0");

  // Writes `frame` at frame.time_ns. Returns false, with error() saying why, for CAN FD and error
  // frames (the simulated sensors send neither), a time before the epoch, a frame whose id or
  // length its kind cannot carry, or a failed write.
  bool write(const drivers::can::CanFrame& frame) noexcept;

  // Flushes and closes; false, with error(), when that fails.
  bool close() noexcept;

  std::string_view error() const noexcept { return error_.data(); }

 private:
  CandumpWriter(OutputFile file, std::string path,
                std::string_view interface);
  bool fail(std::string_view reason) noexcept;

  OutputFile file_;
  std::string path_;
  std::string interface_;
  std::array<char, 512> error_{};
};

}  // namespace lrodom::sim
