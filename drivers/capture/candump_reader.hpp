#pragma once
// Reads CAN frames out of a `candump -l` log (grammar in candump_line.hpp), each tagged with the
// index of the configured bus its interface maps to. Opening is start-up work and allocates the
// line buffer; next() allocates nothing. A skipped line (comment, malformed, too long, unknown
// interface) is counted in stats(), never an error: only a failing read ends with kError.
//
// Bus mapping: `buses` names each interface to accept and its bus index. An empty table accepts
// every interface as bus 0, the common replay of a single-bus `candump -l can0`; a non-empty
// table is exhaustive, and frames from other interfaces are counted as unknown_interface and
// skipped, so a log of several buses is never merged by accident.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "drivers/can/can_frame.hpp"
#include "drivers/capture/candump_line.hpp"
#include "drivers/capture/candump_stats.hpp"
#include "drivers/capture/line_reader.hpp"

namespace lrodom::drivers::capture {

struct CandumpBus {
  std::string_view interface;  // as the log names it, e.g. "can0"; 1..15 characters
  std::uint8_t bus = 0;        // several interfaces may share one bus
};

enum class CandumpReadStatus : std::uint8_t {
  kFrame,  // `out` holds one
  kEnd,
  kError,  // reading the stream failed; error() says why. Later calls return kError again.
};

class CandumpReader {
 public:
  static constexpr std::size_t kMaxBuses = can::kMaxBuses;

  // Opens a log file. On failure returns nullptr and sets `error` to a message that starts with
  // the path or names the bad bus table entry, e.g. "buses[1].interface: 'can0' appears twice".
  static std::unique_ptr<CandumpReader> open(const std::string& path,
                                             std::span<const CandumpBus> buses, std::string& error);

  // The same over an open stream (fmemopen for the fuzzer, stdin), named `name` in messages.
  // Takes ownership of `file` in every case: the reader closes it, or open closes it on failure.
  static std::unique_ptr<CandumpReader> open(std::FILE* file, std::string_view name,
                                             std::span<const CandumpBus> buses, std::string& error);

  ~CandumpReader();
  CandumpReader(const CandumpReader&) = delete;
  CandumpReader& operator=(const CandumpReader&) = delete;

  CandumpReadStatus next(can::CanFrame& out) noexcept;

  // After kError: "<name>: line <n>: <strerror>". Empty otherwise.
  std::string_view error() const noexcept { return error_.data(); }

  const CandumpStats& stats() const noexcept { return stats_; }
  // 1-based number of the line last read.
  std::uint64_t line_number() const noexcept { return lines_.line_number(); }
  // Bytes behind the lines read so far and the file's size, for progress reports; file_size()
  // is 0 when the stream is not a regular file.
  std::uint64_t bytes_consumed() const noexcept { return lines_.bytes_consumed(); }
  std::uint64_t file_size() const noexcept { return file_size_; }

 private:
  struct BusEntry {
    std::array<char, kMaxInterfaceName> name{};
    std::uint8_t length = 0;
    std::uint8_t bus = 0;
  };

  CandumpReader(std::FILE* file, std::string_view name, std::span<const BusEntry> buses,
                std::uint64_t file_size);

  // The bus of `interface`, or false when the table is not empty and lacks it.
  bool find_bus(std::string_view interface, std::uint8_t& bus) const noexcept;
  void count_unknown_interface(std::string_view interface) noexcept;

  std::FILE* file_;
  std::string name_;
  std::array<BusEntry, kMaxBuses> buses_{};
  std::size_t bus_count_ = 0;
  std::uint64_t file_size_ = 0;
  LineReader lines_;
  CandumpLine parsed_;
  CandumpStats stats_;
  std::array<char, 256> error_{};
};

}  // namespace lrodom::drivers::capture
