#pragma once
// What a candump log reader delivered and skipped, as named counters, plus where the first
// problems were, so a damaged log can be reported as "line 17: bad hex digit in data" without
// logging every line.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "drivers/capture/candump_line.hpp"

namespace lrodom::drivers::capture {

struct CandumpProblem {
  std::uint64_t line = 0;  // 1-based
  CandumpLineStatus status = CandumpLineStatus::kFrame;
};

struct CandumpStats {
  static constexpr std::size_t kMaxProblems = 8;

  std::uint64_t lines = 0;              // every line read, skipped or not
  std::uint64_t frames = 0;             // delivered
  std::uint64_t frames_tx = 0;          // of those, marked T (sent by the logging host)
  std::uint64_t comments = 0;           // lines not starting with '(', blank lines included
  std::uint64_t too_long = 0;           // longer than kMaxCandumpLineLength
  std::uint64_t unknown_interface = 0;  // well-formed frames from an interface not configured
  std::uint64_t malformed = 0;          // the sum of malformed_by_reason
  // Indexed by CandumpLineStatus; the entries for kFrame, kNotARecord and kTooLong stay 0.
  std::array<std::uint64_t, kCandumpLineStatusCount> malformed_by_reason{};

  // The first kMaxProblems malformed or too-long lines, in file order.
  std::array<CandumpProblem, kMaxProblems> first_problems{};
  std::size_t problem_count = 0;

  // The first unknown interface name (cut to kMaxInterfaceName), and its line, for the report.
  std::array<char, kMaxInterfaceName + 1> first_unknown_interface{};
  std::uint64_t first_unknown_interface_line = 0;
};

// Counts one skipped line under its status: kNotARecord as a comment, kTooLong as too long,
// every other status but kFrame as malformed.
void count_skipped(CandumpStats& stats, std::uint64_t line, CandumpLineStatus status) noexcept;

// "lines=20 frames=17 comments=1 malformed=2 [bad hex digit in data=2] (line 17: bad hex digit
// in data; line 19: ...)": lines and frames always, the other counters when not zero. For tools
// and logs; allocates.
std::string to_string(const CandumpStats& stats);

}  // namespace lrodom::drivers::capture
