#include "drivers/capture/candump_line.hpp"

#include <array>
#include <limits>

namespace lrodom::drivers::capture {
namespace {

using Status = CandumpLineStatus;

constexpr std::uint32_t kErrorFlag = 0x20000000;     // CAN_ERR_FLAG in linux/can.h
constexpr std::uint32_t kOtherIdFlags = 0xC0000000;  // CAN_EFF_FLAG | CAN_RTR_FLAG

// -1 for a character that is not a hex digit; a table because this runs for every data nibble.
constexpr std::array<std::int8_t, 256> kHexValue = [] {
  std::array<std::int8_t, 256> t{};
  t.fill(-1);
  for (int c = 0; c < 10; ++c) t['0' + c] = static_cast<std::int8_t>(c);
  for (int c = 0; c < 6; ++c) {
    t['A' + c] = static_cast<std::int8_t>(10 + c);
    t['a' + c] = static_cast<std::int8_t>(10 + c);
  }
  return t;
}();

int hex_value(char c) noexcept { return kHexValue[static_cast<unsigned char>(c)]; }
bool is_blank(char c) noexcept { return c == ' ' || c == '\t'; }
bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

std::size_t skip_blanks(std::string_view s, std::size_t i) noexcept {
  while (i < s.size() && is_blank(s[i])) ++i;
  return i;
}

std::size_t token_end(std::string_view s, std::size_t i) noexcept {
  while (i < s.size() && !is_blank(s[i])) ++i;
  return i;
}

bool valid_fd_length(std::size_t n) noexcept {
  return n <= 8 || n == 12 || n == 16 || n == 20 || n == 24 || n == 32 || n == 48 || n == 64;
}

// "(SECONDS.FRACTION)" at the start of `line`; `i` ends past the ')'.
Status parse_time(std::string_view line, std::size_t& i, core::TimeNs& out) noexcept {
  constexpr core::TimeNs kMax = std::numeric_limits<core::TimeNs>::max();
  i = 1;  // past '('
  const std::size_t seconds_begin = i;
  core::TimeNs seconds = 0;
  for (; i < line.size() && is_digit(line[i]); ++i) {
    // Stop before the multiplication can overflow; such a time is out of range anyway.
    if (seconds > kMax / core::kNsPerSec) return Status::kTimestampOutOfRange;
    seconds = seconds * 10 + (line[i] - '0');
  }
  if (i == seconds_begin || i == line.size() || line[i] != '.') return Status::kBadTimestamp;
  ++i;
  const std::size_t fraction_begin = i;
  core::TimeNs fraction = 0;
  // At most 10 digits are accumulated, so `fraction` cannot overflow; more are rejected below.
  for (; i < line.size() && is_digit(line[i]); ++i) {
    if (i - fraction_begin < 10) fraction = fraction * 10 + (line[i] - '0');
  }
  if (i == line.size() || line[i] != ')') return Status::kBadTimestamp;
  const std::size_t digits = i - fraction_begin;
  ++i;
  if (digits == 6) {
    fraction *= core::kNsPerUs;
  } else if (digits != 9) {
    return Status::kBadFractionDigits;
  }
  if (seconds > (kMax - fraction) / core::kNsPerSec) return Status::kTimestampOutOfRange;
  out = seconds * core::kNsPerSec + fraction;
  return Status::kFrame;
}

// The id before the first '#' of `frame`; sets id and the extended / error flags.
Status parse_id(std::string_view frame, std::size_t hash, can::CanFrame& out) noexcept {
  if (hash != 3 && hash != 8) return Status::kBadIdLength;
  std::uint32_t value = 0;
  for (std::size_t k = 0; k < hash; ++k) {
    const int v = hex_value(frame[k]);
    if (v < 0) return Status::kBadIdDigit;
    value = (value << 4) | static_cast<std::uint32_t>(v);
  }
  if (hash == 3) {
    if (value > can::kStandardIdMask) return Status::kIdOutOfRange;
  } else if ((value & kErrorFlag) != 0) {
    // can-utils prints an error frame's id as the class bits plus CAN_ERR_FLAG only.
    if ((value & kOtherIdFlags) != 0) return Status::kIdOutOfRange;
    value &= can::kExtendedIdMask;
    out.flags |= can::kError;
  } else {
    if (value > can::kExtendedIdMask) return Status::kIdOutOfRange;
    out.flags |= can::kExtendedId;
  }
  out.id = value;
  return Status::kFrame;
}

// Data bytes from s[i]: pairs of hex digits, a '.' allowed between two bytes. Stops at the end
// of `s` or, when `stop_at_dlc`, at a '_' between bytes; `i` ends there.
Status parse_bytes(std::string_view s, std::size_t& i, std::size_t max_bytes, bool stop_at_dlc,
                   can::CanFrame& out) noexcept {
  std::size_t n = 0;
  while (i < s.size()) {
    if (s[i] == '.') {
      if (n == 0 || i + 1 == s.size() || s[i + 1] == '.' || s[i + 1] == '_') {
        return Status::kBadSeparator;
      }
      ++i;
    }
    const int hi = hex_value(s[i]);
    if (hi < 0) {
      if (stop_at_dlc && s[i] == '_') break;
      return Status::kBadHexInData;
    }
    if (i + 1 == s.size()) return Status::kOddHexDigits;
    const int lo = hex_value(s[i + 1]);
    if (lo < 0) {
      // "1.1" or "123_E": a lone nibble before a separator.
      return (s[i + 1] == '.' || s[i + 1] == '_') ? Status::kOddHexDigits : Status::kBadHexInData;
    }
    if (n == max_bytes) return Status::kTooManyBytes;
    out.data[n++] = static_cast<std::uint8_t>((hi << 4) | lo);
    i += 2;
  }
  out.len = static_cast<std::uint8_t>(n);
  return Status::kFrame;
}

// "_<dlc>" at s[i], allowed only after 8 bytes; `i` ends at the end of `s` on success.
Status parse_raw_dlc(std::string_view s, std::size_t& i, can::CanFrame& out) noexcept {
  if (out.len != can::kMaxClassicData || s.size() - i != 2) return Status::kBadRawDlc;
  const int dlc = hex_value(s[i + 1]);
  if (dlc < 9) return Status::kBadRawDlc;  // also -1: not a hex digit
  out.raw_dlc = static_cast<std::uint8_t>(dlc);
  i = s.size();
  return Status::kFrame;
}

// Everything after "##": the flags digit, then the data.
Status parse_fd(std::string_view s, std::size_t i, can::CanFrame& out) noexcept {
  if (i < s.size() && s[i] == '#') return Status::kCanXl;
  if ((out.flags & can::kError) != 0) return Status::kBadErrorFrame;
  if (i == s.size()) return Status::kBadFdFlags;
  const int flags = hex_value(s[i]);
  if (flags < 0) return Status::kBadFdFlags;
  out.flags |= can::kFd;
  if ((flags & 0x1) != 0) out.flags |= can::kBitRateSwitch;        // CANFD_BRS
  if ((flags & 0x2) != 0) out.flags |= can::kErrorStateIndicator;  // CANFD_ESI
  ++i;
  const Status status = parse_bytes(s, i, can::kMaxFdData, false, out);
  if (status != Status::kFrame) return status;
  return valid_fd_length(out.len) ? Status::kFrame : Status::kBadFdLength;
}

// Everything after "#R": an optional length digit, then an optional raw DLC.
Status parse_remote(std::string_view s, std::size_t i, can::CanFrame& out) noexcept {
  if ((out.flags & can::kError) != 0) return Status::kBadErrorFrame;
  out.flags |= can::kRemote;
  if (i == s.size()) return Status::kFrame;
  const int len = hex_value(s[i]);
  if (len < 0 || len > static_cast<int>(can::kMaxClassicData)) return Status::kBadRemoteLength;
  out.len = static_cast<std::uint8_t>(len);
  ++i;
  if (i == s.size()) return Status::kFrame;
  if (s[i] != '_') return Status::kBadRemoteLength;
  return parse_raw_dlc(s, i, out);
}

Status parse_frame(std::string_view s, can::CanFrame& out) noexcept {
  const std::size_t hash = s.find('#');
  if (hash == std::string_view::npos) return Status::kBadIdLength;
  Status status = parse_id(s, hash, out);
  if (status != Status::kFrame) return status;
  std::size_t i = hash + 1;
  if (i < s.size() && s[i] == '#') return parse_fd(s, i + 1, out);
  if (i < s.size() && (s[i] == 'R' || s[i] == 'r')) return parse_remote(s, i + 1, out);
  status = parse_bytes(s, i, can::kMaxClassicData, true, out);
  if (status != Status::kFrame || i == s.size()) return status;
  return parse_raw_dlc(s, i, out);
}

}  // namespace

std::string_view to_string(CandumpLineStatus status) noexcept {
  switch (status) {
    case Status::kFrame:
      return "frame";
    case Status::kNotARecord:
      return "not a record (comment or blank line)";
    case Status::kTooLong:
      return "line too long";
    case Status::kBadTimestamp:
      return "bad timestamp, expected (SECONDS.FRACTION) and a space";
    case Status::kBadFractionDigits:
      return "timestamp fraction has neither 6 nor 9 digits";
    case Status::kTimestampOutOfRange:
      return "timestamp out of range";
    case Status::kMissingInterface:
      return "no interface name";
    case Status::kMissingFrame:
      return "no CAN frame after the interface name";
    case Status::kBadIdLength:
      return "CAN id of neither 3 nor 8 hex digits before '#'";
    case Status::kBadIdDigit:
      return "bad hex digit in CAN id";
    case Status::kIdOutOfRange:
      return "CAN id out of range";
    case Status::kBadHexInData:
      return "bad hex digit in data";
    case Status::kOddHexDigits:
      return "odd number of hex digits in data";
    case Status::kBadSeparator:
      return "'.' not between two data bytes";
    case Status::kTooManyBytes:
      return "too many data bytes";
    case Status::kBadFdLength:
      return "not a valid CAN FD length";
    case Status::kBadFdFlags:
      return "bad CAN FD flags digit";
    case Status::kCanXl:
      return "CAN XL frame (not supported)";
    case Status::kBadRemoteLength:
      return "bad remote frame length";
    case Status::kBadRawDlc:
      return "bad _<dlc> suffix";
    case Status::kBadErrorFrame:
      return "error frame marked remote or CAN FD";
    case Status::kTrailingGarbage:
      return "unexpected text after the frame";
  }
  return "unknown";
}

CandumpLineStatus parse_candump_line(std::string_view line, CandumpLine& out) noexcept {
  if (line.size() > kMaxCandumpLineLength) return Status::kTooLong;
  while (!line.empty() && (is_blank(line.back()) || line.back() == '\r')) line.remove_suffix(1);
  if (line.empty() || line.front() != '(') return Status::kNotARecord;
  out = CandumpLine{};

  std::size_t i = 0;
  Status status = parse_time(line, i, out.frame.time_ns);
  if (status != Status::kFrame) return status;
  if (i == line.size()) return Status::kMissingInterface;
  if (!is_blank(line[i])) return Status::kBadTimestamp;

  i = skip_blanks(line, i);
  std::size_t end = token_end(line, i);
  out.interface = line.substr(i, end - i);
  i = skip_blanks(line, end);
  if (i == line.size()) return Status::kMissingFrame;

  end = token_end(line, i);
  status = parse_frame(line.substr(i, end - i), out.frame);
  if (status != Status::kFrame) return status;

  i = skip_blanks(line, end);
  if (i == line.size()) return Status::kFrame;
  if (i + 1 == line.size() && (line[i] == 'R' || line[i] == 'T')) {
    out.direction = line[i] == 'R' ? CandumpDirection::kRx : CandumpDirection::kTx;
    return Status::kFrame;
  }
  return Status::kTrailingGarbage;
}

}  // namespace lrodom::drivers::capture
