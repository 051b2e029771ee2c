// parse_candump_line against hand-computed expectations: every construct of the candump -l
// grammar, exact timestamps, and every malformed variant we could think of.

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "drivers/capture/candump_line.hpp"

namespace lrodom::drivers::capture {
namespace {

using Bytes = std::vector<std::uint8_t>;

CandumpLine parse_ok(std::string_view line) {
  CandumpLine out;
  const CandumpLineStatus status = parse_candump_line(line, out);
  EXPECT_EQ(status, CandumpLineStatus::kFrame) << line << ": " << to_string(status);
  return out;
}

Bytes bytes_of(const can::CanFrame& f) { return {f.bytes().begin(), f.bytes().end()}; }

// "(1.000000) can0 " + frame
std::string line_with(std::string_view frame) { return "(1.000000) can0 " + std::string(frame); }

TEST(CandumpLine, ClassicStandardFrame) {
  const CandumpLine l = parse_ok("(1600000000.123456) can0 123#DEADBEEF");
  EXPECT_EQ(l.frame.time_ns, 1'600'000'000'123'456'000);
  EXPECT_EQ(l.interface, "can0");
  EXPECT_EQ(l.frame.id, 0x123u);
  EXPECT_EQ(l.frame.flags, 0);
  EXPECT_EQ(bytes_of(l.frame), (Bytes{0xDE, 0xAD, 0xBE, 0xEF}));
  EXPECT_EQ(l.frame.raw_dlc, 0);
  EXPECT_EQ(l.frame.bus, 0);
  EXPECT_EQ(l.direction, CandumpDirection::kUnmarked);
}

TEST(CandumpLine, ExtendedFrameWithDotsAndLowerCase) {
  const CandumpLine l = parse_ok(line_with("1abcdef0#11.22.aa"));
  EXPECT_EQ(l.frame.id, 0x1ABCDEF0u);
  EXPECT_EQ(l.frame.flags, can::kExtendedId);
  EXPECT_EQ(bytes_of(l.frame), (Bytes{0x11, 0x22, 0xAA}));
}

TEST(CandumpLine, EightDigitSmallIdIsExtended) {
  const CandumpLine l = parse_ok(line_with("00000123#"));
  EXPECT_EQ(l.frame.id, 0x123u);
  EXPECT_TRUE(l.frame.extended());
  EXPECT_EQ(l.frame.len, 0);
}

TEST(CandumpLine, LargestIds) {
  EXPECT_EQ(parse_ok(line_with("7FF#00")).frame.id, 0x7FFu);
  EXPECT_EQ(parse_ok(line_with("1FFFFFFF#00")).frame.id, 0x1FFFFFFFu);
}

TEST(CandumpLine, PaddedInterfaceTabsAndTrailingSpace) {
  const CandumpLine l = parse_ok("(0000000001.000001)     vcan10\t  7FF#01   \r");
  EXPECT_EQ(l.interface, "vcan10");
  EXPECT_EQ(l.frame.id, 0x7FFu);
  EXPECT_EQ(l.frame.time_ns, 1'000'001'000);
  EXPECT_EQ(bytes_of(l.frame), (Bytes{0x01}));
}

TEST(CandumpLine, RemoteFrames) {
  CandumpLine l = parse_ok(line_with("123#R"));
  EXPECT_EQ(l.frame.flags, can::kRemote);
  EXPECT_EQ(l.frame.len, 0);

  l = parse_ok(line_with("123#R3"));
  EXPECT_EQ(l.frame.flags, can::kRemote);
  EXPECT_EQ(l.frame.len, 3);
  EXPECT_EQ(bytes_of(l.frame), (Bytes{0, 0, 0}));  // SocketCAN's convention: no data, zeros

  l = parse_ok(line_with("1ABCDEF0#r8"));  // can-utils accepts a lower-case r
  EXPECT_EQ(l.frame.flags, can::kRemote | can::kExtendedId);
  EXPECT_EQ(l.frame.len, 8);

  l = parse_ok(line_with("123#R8_E"));
  EXPECT_EQ(l.frame.len, 8);
  EXPECT_EQ(l.frame.raw_dlc, 0xE);
}

TEST(CandumpLine, RawDlcOfEightByteClassicFrames) {
  for (int dlc = 9; dlc <= 15; ++dlc) {
    const char digit = "0123456789ABCDEF"[dlc];
    const CandumpLine l = parse_ok(line_with(std::string("123#1122334455667788_") + digit));
    EXPECT_EQ(l.frame.raw_dlc, dlc);
    EXPECT_EQ(l.frame.len, 8);
    EXPECT_EQ(l.frame.data[7], 0x88);
  }
  EXPECT_EQ(parse_ok(line_with("123#11.22.33.44.55.66.77.88_f")).frame.raw_dlc, 15);
}

TEST(CandumpLine, FdFlagsEveryNibble) {
  for (int flags = 0; flags < 16; ++flags) {
    const char digit = "0123456789abcdef"[flags];
    const CandumpLine l = parse_ok(line_with(std::string("123##") + digit + "1122"));
    std::uint8_t expected = can::kFd;
    if ((flags & 1) != 0) expected |= can::kBitRateSwitch;
    if ((flags & 2) != 0) expected |= can::kErrorStateIndicator;
    EXPECT_EQ(l.frame.flags, expected) << "flags " << flags;
    EXPECT_EQ(bytes_of(l.frame), (Bytes{0x11, 0x22}));
  }
}

TEST(CandumpLine, FdEveryValidLength) {
  for (std::size_t len : {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64}) {
    std::string frame = "12345678##5";
    Bytes expected;
    for (std::size_t k = 0; k < len; ++k) {
      const auto b = static_cast<std::uint8_t>(0xA0 + k);
      expected.push_back(b);
      frame += "0123456789ABCDEF"[b >> 4];
      frame += "0123456789ABCDEF"[b & 0xF];
      if (k + 1 < len && k % 3 == 0) frame += '.';
    }
    const CandumpLine l = parse_ok(line_with(frame));
    EXPECT_EQ(l.frame.flags, can::kFd | can::kBitRateSwitch | can::kExtendedId);
    EXPECT_EQ(bytes_of(l.frame), expected) << "len " << len;
  }
}

TEST(CandumpLine, ErrorFrame) {
  // CAN_ERR_FLAG | CAN_ERR_CRTL, data[1] = CAN_ERR_CRTL_RX_WARNING (linux/can/error.h).
  const CandumpLine l = parse_ok(line_with("20000004#0004000000000000"));
  EXPECT_EQ(l.frame.flags, can::kError);
  EXPECT_EQ(l.frame.id, 0x4u);
  EXPECT_EQ(bytes_of(l.frame), (Bytes{0, 4, 0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(parse_ok(line_with("3FFFFFFF#")).frame.id, 0x1FFFFFFFu);
}

TEST(CandumpLine, DirectionMarks) {
  EXPECT_EQ(parse_ok(line_with("123#00 R")).direction, CandumpDirection::kRx);
  EXPECT_EQ(parse_ok(line_with("123#00 T")).direction, CandumpDirection::kTx);
  EXPECT_EQ(parse_ok(line_with("123##100  T \r")).direction, CandumpDirection::kTx);
}

TEST(CandumpLine, ParsesIntoACleanFrame) {
  CandumpLine l;
  ASSERT_EQ(parse_candump_line(line_with("12345678##3" + std::string(128, 'F')) + " T", l),
            CandumpLineStatus::kFrame);
  ASSERT_EQ(parse_candump_line(line_with("123#01"), l), CandumpLineStatus::kFrame);
  EXPECT_EQ(l.frame.flags, 0);
  EXPECT_EQ(l.frame.len, 1);
  EXPECT_EQ(l.frame.data[1], 0);
  EXPECT_EQ(l.direction, CandumpDirection::kUnmarked);
}

struct TimeCase {
  const char* stamp;
  core::TimeNs ns;
};

TEST(CandumpLine, ExactTimestamps) {
  constexpr core::TimeNs kMax = std::numeric_limits<core::TimeNs>::max();
  const TimeCase cases[] = {
      {"(0.000000)", 0},
      {"(0.000001)", 1'000},
      {"(0.000000001)", 1},
      {"(1.999999)", 1'999'999'000},
      {"(0000000012.000034)", 12'000'034'000},
      // As a double 1600000000.123456789 is 1600000000.1234567165..., so any route through
      // floating point would miss this by tens of nanoseconds.
      {"(1600000000.123456789)", 1'600'000'000'123'456'789},
      {"(1699999999.999999)", 1'699'999'999'999'999'000},
      {"(9223372036.854775)", 9'223'372'036'854'775'000},
      {"(9223372036.854775807)", kMax},
  };
  for (const TimeCase& c : cases) {
    EXPECT_EQ(parse_ok(std::string(c.stamp) + " can0 123#").frame.time_ns, c.ns) << c.stamp;
  }
}

struct BadCase {
  std::string line;
  CandumpLineStatus status;
};

std::string fd_with_bytes(std::size_t n) { return "123##0" + std::string(2 * n, 'A'); }

TEST(CandumpLine, MalformedLines) {
  using S = CandumpLineStatus;
  const std::string ok_time = "(1600000000.000000) can0 ";
  const std::vector<BadCase> cases = {
      // Not records at all: skipped as comments. A missing '(' cannot be told from a comment.
      {"", S::kNotARecord},
      {"   ", S::kNotARecord},
      {"# candump log", S::kNotARecord},
      {"1600000000.000000) can0 123#00", S::kNotARecord},
      {" (1600000000.000000) can0 123#00", S::kNotARecord},
      // Timestamp.
      {"(1600000000.000000 can0 123#00", S::kBadTimestamp},
      {"(1600000000) can0 123#00", S::kBadTimestamp},
      {"(.000000) can0 123#00", S::kBadTimestamp},
      {"(-1.000000) can0 123#00", S::kBadTimestamp},
      {"(16000a0000.000000) can0 123#00", S::kBadTimestamp},
      {"(1600000000.0000a0) can0 123#00", S::kBadTimestamp},
      {"(1600000000.000000)can0 123#00", S::kBadTimestamp},
      {"(", S::kBadTimestamp},
      {"(1600000000.0000000) can0 123#00", S::kBadFractionDigits},
      {"(1600000000.00000) can0 123#00", S::kBadFractionDigits},
      {"(1600000000.000) can0 123#00", S::kBadFractionDigits},
      {"(1600000000.) can0 123#00", S::kBadFractionDigits},
      {"(1600000000.0000000000000000000000000) can0 123#00", S::kBadFractionDigits},
      {"(9223372036.854775808) can0 123#00", S::kTimestampOutOfRange},
      {"(9223372036.854776) can0 123#00", S::kTimestampOutOfRange},
      {"(9223372037.000000) can0 123#00", S::kTimestampOutOfRange},
      {"(99999999999999999999999999.000000) can0 123#00", S::kTimestampOutOfRange},
      // Fields missing.
      {"(1600000000.000000)", S::kMissingInterface},
      {"(1600000000.000000)   ", S::kMissingInterface},
      {"(1600000000.000000) can0", S::kMissingFrame},
      {"(1600000000.000000) 123#00", S::kMissingFrame},
      // Id.
      {ok_time + "1234#00", S::kBadIdLength},
      {ok_time + "12#00", S::kBadIdLength},
      {ok_time + "123456789#00", S::kBadIdLength},
      {ok_time + "#00", S::kBadIdLength},
      {ok_time + "12300", S::kBadIdLength},
      {ok_time + "12G#00", S::kBadIdDigit},
      {ok_time + "1234567 #00", S::kBadIdLength},
      {ok_time + "1234567G#00", S::kBadIdDigit},
      {ok_time + "800#00", S::kIdOutOfRange},
      {ok_time + "FFF#00", S::kIdOutOfRange},
      {ok_time + "20000000000#00", S::kBadIdLength},
      {ok_time + "40000000#00", S::kIdOutOfRange},
      {ok_time + "80000123#00", S::kIdOutOfRange},
      {ok_time + "A0000001#00", S::kIdOutOfRange},
      {ok_time + "60000001#00", S::kIdOutOfRange},
      // Data.
      {ok_time + "123#0G", S::kBadHexInData},
      {ok_time + "123#G0", S::kBadHexInData},
      {ok_time + "123#11#22", S::kBadHexInData},
      {ok_time + "123#11-22", S::kBadHexInData},
      {ok_time + std::string("123#1\0", 6) + "1", S::kBadHexInData},
      {ok_time + "123#1", S::kOddHexDigits},
      {ok_time + "123#112", S::kOddHexDigits},
      {ok_time + "123#1.1", S::kOddHexDigits},
      {ok_time + "123#.11", S::kBadSeparator},
      {ok_time + "123#11.", S::kBadSeparator},
      {ok_time + "123#11..22", S::kBadSeparator},
      {ok_time + "123#.", S::kBadSeparator},
      {ok_time + "123#112233445566778899", S::kTooManyBytes},
      {ok_time + "123#1122334455667788.99", S::kTooManyBytes},
      {ok_time + fd_with_bytes(65), S::kTooManyBytes},
      {ok_time + fd_with_bytes(9), S::kBadFdLength},
      {ok_time + fd_with_bytes(13), S::kBadFdLength},
      {ok_time + fd_with_bytes(63), S::kBadFdLength},
      {ok_time + "123##", S::kBadFdFlags},
      {ok_time + "123##G00", S::kBadFdFlags},
      {ok_time + "123##R", S::kBadFdFlags},
      {ok_time + "123##0_E", S::kBadHexInData},
      {ok_time + "123###11", S::kCanXl},
      {ok_time + "123#R9", S::kBadRemoteLength},
      {ok_time + "123#RX", S::kBadRemoteLength},
      {ok_time + "123#R33", S::kBadRemoteLength},
      {ok_time + "123#R11", S::kBadRemoteLength},
      {ok_time + "123#R3_E", S::kBadRawDlc},
      {ok_time + "123#11223344556677_E", S::kBadRawDlc},
      {ok_time + "123#_E", S::kBadRawDlc},
      {ok_time + "123#1122334455667788_8", S::kBadRawDlc},
      {ok_time + "123#1122334455667788_G", S::kBadRawDlc},
      {ok_time + "123#1122334455667788_", S::kBadRawDlc},
      {ok_time + "123#1122334455667788_EE", S::kBadRawDlc},
      {ok_time + "123#11.22.33.44.55.66.77.88._E", S::kBadSeparator},
      {ok_time + "20000080#R", S::kBadErrorFrame},
      {ok_time + "20000080##0", S::kBadErrorFrame},
      // After the frame.
      {ok_time + "123#00 X", S::kTrailingGarbage},
      {ok_time + "123#00 r", S::kTrailingGarbage},
      {ok_time + "123#00 RX", S::kTrailingGarbage},
      {ok_time + "123#00 R T", S::kTrailingGarbage},
      {ok_time + "123#00 123#00", S::kTrailingGarbage},
      // Length.
      {ok_time + "123#00" + std::string(kMaxCandumpLineLength, ' '), S::kTooLong},
      {std::string(kMaxCandumpLineLength + 1, '#'), S::kTooLong},
  };
  for (const BadCase& c : cases) {
    CandumpLine out;
    EXPECT_EQ(parse_candump_line(c.line, out), c.status)
        << "'" << c.line << "' expected " << to_string(c.status);
  }
}

TEST(CandumpLine, LongestLineAllowed) {
  std::string line = line_with("123#00");
  line.insert(11, kMaxCandumpLineLength - line.size(), ' ');  // pad the interface name
  ASSERT_EQ(line.size(), kMaxCandumpLineLength);
  EXPECT_EQ(parse_ok(line).interface, "can0");
}

TEST(CandumpLine, EveryStatusHasItsOwnReason) {
  for (std::size_t a = 0; a < kCandumpLineStatusCount; ++a) {
    const std::string_view reason = to_string(static_cast<CandumpLineStatus>(a));
    EXPECT_NE(reason, "unknown");
    for (std::size_t b = 0; b < a; ++b) {
      EXPECT_NE(reason, to_string(static_cast<CandumpLineStatus>(b)));
    }
  }
}

}  // namespace
}  // namespace lrodom::drivers::capture
