#pragma once
// One line of a `candump -l` log (can-utils) to a CAN frame: a pure parser, no I/O, no
// allocation. The grammar, as candump writes it and as this parser accepts it:
//
//   (SECONDS.FRACTION) IFACE FRAME [R|T]
//
// - SECONDS are decimal digits; FRACTION has 6 digits (microseconds, classic candump) or 9
//   (nanoseconds). Any other count is rejected: guessing a unit would shift time silently.
// - One or more spaces or tabs separate the fields: candump right-aligns IFACE to the longest
//   interface name, so several spaces before it are normal.
// - FRAME, classic:  III#DD..  or  IIIIIIII#DD..  (3 hex digits: 11-bit id, 8: 29-bit id), up to
//   8 bytes, a '.' allowed between two bytes; III#R or III#R<len> is a remote frame; an 8-byte
//   frame (data or remote) may end in _<dlc> with a raw DLC of 9..F.
//   CAN FD: III##<flags><DD..> with one flags hex digit (bit 0 BRS, bit 1 ESI, bit 2 FDF as
//   kernels since 6.2 set it, bit 3 unused: all accepted) and a valid FD length.
//   Error frame: 8 id digits with 0x20000000 (CAN_ERR_FLAG) set; the id becomes the error class.
// - The optional R / T after the frame is the rx/tx mark of newer candump (`-x`).
// Hex digits may be upper or lower case, as can-utils accepts both. Trailing spaces and a '\r'
// (a log edited on Windows) are ignored.
//
// Stricter than can-utils' parse_canframe, which masks or truncates instead of refusing: a 3-digit
// id above 0x7FF, more than 8 classic bytes, a FD length between the valid ones and a '.' that is
// not between two bytes are rejected here, because a log holding them is damaged.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "drivers/can/can_frame.hpp"

namespace lrodom::drivers::capture {

// Longer lines are refused unread. The longest line of the grammar with a 15-character interface
// name, 10 digits of seconds and one space between fields is 243 characters (9 fraction digits,
// a 64-byte FD frame with a '.' between bytes, a T mark); the margin is for wider padding.
inline constexpr std::size_t kMaxCandumpLineLength = 512;

// Linux interface names have at most IFNAMSIZ - 1 characters. The parser accepts longer names
// (other tools write logs too); they can match no configured bus.
inline constexpr std::size_t kMaxInterfaceName = 15;

enum class CandumpLineStatus : std::uint8_t {
  kFrame,              // `out` holds a frame
  kNotARecord,         // does not start with '(': a comment, a blank line, a header; skip it
  kTooLong,            // longer than kMaxCandumpLineLength
  kBadTimestamp,       // not "(DIGITS.DIGITS)" followed by a space
  kBadFractionDigits,  // fraction of neither 6 nor 9 digits
  kTimestampOutOfRange,
  kMissingInterface,
  kMissingFrame,
  kBadIdLength,  // not 3 or 8 hex digits before the '#'
  kBadIdDigit,
  kIdOutOfRange,  // above 0x7FF in 3 digits, above 0x1FFFFFFF in 8, or error flag plus others
  kBadHexInData,
  kOddHexDigits,
  kBadSeparator,  // a '.' that is not between two bytes
  kTooManyBytes,  // above 8 classic or 64 FD
  kBadFdLength,   // 9..63 bytes but not 12, 16, 20, 24, 32 or 48
  kBadFdFlags,    // no hex digit after "##"
  kCanXl,         // "###": a CAN XL frame, which lrodom has no use for
  kBadRemoteLength,
  kBadRawDlc,      // "_" not after 8 bytes, or not followed by exactly one digit 9..F
  kBadErrorFrame,  // the error flag on a remote or CAN FD frame
  kTrailingGarbage,
};
inline constexpr std::size_t kCandumpLineStatusCount =
    static_cast<std::size_t>(CandumpLineStatus::kTrailingGarbage) + 1;

// Why a line was skipped, in words for a report ("line 17: bad hex digit in data").
std::string_view to_string(CandumpLineStatus status) noexcept;

enum class CandumpDirection : std::uint8_t {
  kUnmarked,  // no R/T mark (older candump, or -x not given)
  kRx,
  kTx,
};

struct CandumpLine {
  // frame.time_ns is the log's time; frame.bus is 0 (the reader maps the interface). A remote
  // frame's len is the requested length and its data are zero, as SocketCAN delivers it.
  can::CanFrame frame;
  std::string_view interface;  // points into the parsed line
  CandumpDirection direction = CandumpDirection::kUnmarked;
};

// Parses one line without its '\n'. On any status but kFrame, `out` holds no meaning.
CandumpLineStatus parse_candump_line(std::string_view line, CandumpLine& out) noexcept;

}  // namespace lrodom::drivers::capture
