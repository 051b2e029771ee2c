// Fuzzes the candump log reader: the input as a whole log through CandumpReader (fmemopen), with
// a bus table so unknown interfaces are exercised too, and each of its lines through
// parse_candump_line on its own, checking the invariants every parsed frame must hold.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "drivers/capture/candump_line.hpp"
#include "drivers/capture/candump_reader.hpp"

namespace {

namespace can = lrodom::drivers::can;
namespace capture = lrodom::drivers::capture;

bool valid_fd_length(std::size_t n) {
  return n <= 8 || n == 12 || n == 16 || n == 20 || n == 24 || n == 32 || n == 48 || n == 64;
}

void check(const can::CanFrame& f) {
  const bool ok =
      (f.error() ? f.id <= can::kExtendedIdMask && !f.extended() && !f.remote() && !f.fd()
                 : f.id <= (f.extended() ? can::kExtendedIdMask : can::kStandardIdMask)) &&
      (f.fd() ? valid_fd_length(f.len) && !f.remote() && f.raw_dlc == 0
              : f.len <= can::kMaxClassicData &&
                    (f.raw_dlc == 0 || (f.len == 8 && f.raw_dlc >= 9 && f.raw_dlc <= 15))) &&
      (f.fd() || (f.flags & (can::kBitRateSwitch | can::kErrorStateIndicator)) == 0) &&
      f.time_ns >= 0;
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    capture::CandumpLine line;
    if (capture::parse_candump_line(text.substr(begin, end - begin), line) ==
        capture::CandumpLineStatus::kFrame) {
      check(line.frame);
      // The interface is a view into the line.
      if (line.interface.empty() || line.interface.data() < text.data() ||
          line.interface.data() + line.interface.size() > text.data() + end) {
        __builtin_trap();
      }
    }
    begin = end + 1;
  }

  if (size == 0) return 0;  // fmemopen refuses an empty buffer
  // Read-only mode: fmemopen takes a non-const pointer but never writes through it here.
  std::FILE* file = fmemopen(const_cast<std::uint8_t*>(data), size, "rb");
  if (file == nullptr) return 0;
  static constexpr capture::CandumpBus kBuses[] = {{"can0", 0}, {"can1", 1}};
  std::string error;
  auto reader = capture::CandumpReader::open(file, "fuzz", kBuses, error);
  if (reader == nullptr) __builtin_trap();  // the table is valid, so open cannot fail
  can::CanFrame frame;
  std::uint64_t frames = 0;
  while (reader->next(frame) == capture::CandumpReadStatus::kFrame) {
    check(frame);
    if (frame.bus > 1) __builtin_trap();
    ++frames;
  }
  const capture::CandumpStats& s = reader->stats();
  if (s.frames != frames || reader->bytes_consumed() != size ||
      s.lines != s.frames + s.comments + s.too_long + s.unknown_interface + s.malformed) {
    __builtin_trap();
  }
  return 0;
}
