// CandumpReader against can-utils' own reading of the same log: log2long (Debian's can-utils
// 2020.11) prints every frame's id, kind, length and bytes in its long format, and log2asc
// prints each frame's channel and, for CAN FD, the BRS and ESI bits. The test parses their text
// with small parsers of its own and compares every frame.
//
// What can-utils 2020.11 cannot tell us, covered by hand-computed cases in test_candump_line:
// the _<dlc> suffix (both tools ignore it and print 8 bytes), the R/T marks (ignored), the value
// of 9-digit fractions (log2long copies the timestamp text; log2asc reads the 9 digits as
// microseconds), and FD flags other than BRS/ESI (log2long shows none).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/capture/candump_reader.hpp"
#include "temp_file.hpp"

namespace lrodom::drivers::capture {
namespace {

using test::read_text;
using test::TempFile;

constexpr const char* kLog2long = "/usr/bin/log2long";
constexpr const char* kLog2asc = "/usr/bin/log2asc";
// log2asc numbers the interfaces it is given from 1, in this order; the reader gets the same
// table with bus = channel - 1. "can7" appears in the log but is configured in neither.
constexpr CandumpBus kBuses[] = {{"can0", 0}, {"can1", 1}, {"vcan10", 2}};

bool have(const char* program) { return ::access(program, X_OK) == 0; }

// Runs `command` through the shell; true when it exited 0.
bool run(const std::string& command) { return std::system(command.c_str()) == 0; }

// ---- The log: every kind of frame, written the way candump writes it -----------------------

struct Generated {
  std::string text;
  std::vector<std::uint8_t> raw_dlc;  // per line, what the generator put after '_' (or 0)
  std::size_t tx_lines = 0;           // lines of configured interfaces marked T
};

std::string hex_byte(std::uint8_t b, bool lower) {
  const char* digits = lower ? "0123456789abcdef" : "0123456789ABCDEF";
  return {digits[b >> 4], digits[b & 0xF]};
}

Generated generate_log(std::size_t lines) {
  static constexpr std::size_t kFdLengths[] = {0, 1, 5, 8, 12, 16, 20, 24, 32, 48, 64};
  static constexpr const char* kInterfaces[] = {"can0", "can1", "vcan10", "can7"};
  std::mt19937 rng(20240611);
  const auto pick = [&rng](std::uint32_t n) { return static_cast<std::uint32_t>(rng() % n); };
  Generated g;
  std::uint64_t micros = 1'600'000'000'000'000;
  for (std::size_t k = 0; k < lines; ++k) {
    micros += 1 + pick(5000);
    char stamp[40];
    if (pick(4) == 0) {  // nanoseconds
      std::snprintf(stamp, sizeof stamp, "(%010llu.%06llu%03u)",
                    static_cast<unsigned long long>(micros / 1'000'000),
                    static_cast<unsigned long long>(micros % 1'000'000), pick(1000));
    } else {
      std::snprintf(stamp, sizeof stamp, "(%010llu.%06llu)",
                    static_cast<unsigned long long>(micros / 1'000'000),
                    static_cast<unsigned long long>(micros % 1'000'000));
    }
    const char* interface = kInterfaces[pick(4)];
    char name[16];
    std::snprintf(name, sizeof name, "%6s", interface);  // candump's right alignment

    const bool lower = pick(5) == 0;
    const bool dots = pick(6) == 0;
    const bool extended = pick(2) == 0;
    char id[16];
    if (extended) {
      std::snprintf(id, sizeof id, lower ? "%08x" : "%08X",
                    static_cast<unsigned>(rng() & 0x1FFFFFFF));
    } else {
      std::snprintf(id, sizeof id, lower ? "%03x" : "%03X", pick(0x800));
    }
    std::string frame;
    std::uint8_t raw_dlc = 0;
    const auto data = [&](std::size_t n) {
      std::string s;
      for (std::size_t b = 0; b < n; ++b) {
        if (dots && b != 0) s += '.';
        s += hex_byte(static_cast<std::uint8_t>(rng()), lower);
      }
      return s;
    };
    switch (pick(5)) {
      case 0:
      case 1: {  // classic data frame, sometimes with a raw DLC
        const std::size_t n = pick(9);
        frame = std::string(id) + "#" + data(n);
        if (n == 8 && pick(3) == 0) {
          raw_dlc = static_cast<std::uint8_t>(9 + pick(7));
          frame += "_" + hex_byte(raw_dlc, lower).substr(1);
        }
        break;
      }
      case 2: {                            // remote frame
        const std::uint32_t n = pick(10);  // 9: no length digit
        frame = std::string(id) + (lower ? "#r" : "#R");
        if (n < 9) frame += static_cast<char>('0' + n);
        break;
      }
      case 3:  // CAN FD, any flags nibble
        frame = std::string(id) + "##" + hex_byte(static_cast<std::uint8_t>(pick(16)), lower)[1] +
                data(kFdLengths[pick(std::size(kFdLengths))]);
        break;
      default: {  // error frame: CAN_ERR_FLAG plus some class bits, 8 data bytes
        char err[16];
        std::snprintf(err, sizeof err, "%08X", 0x20000000u | pick(0x200));
        frame = std::string(err) + "#" + data(8);
        break;
      }
    }
    const std::uint32_t mark = pick(4);  // 0: R, 1: T, else none
    const char* suffix = mark == 0 ? " R" : mark == 1 ? " T" : "";
    if (mark == 1 && std::string_view(interface) != "can7") ++g.tx_lines;
    g.text += std::string(stamp) + " " + name + " " + frame + suffix + "\n";
    if (std::string_view(interface) != "can7") g.raw_dlc.push_back(raw_dlc);
  }
  return g;
}

// ---- Parsers of can-utils' output, independent of the code under test -----------------------

struct Expected {
  core::TimeNs time_ns = 0;
  std::uint8_t bus = 0;
  std::uint32_t id = 0;
  std::uint8_t flags = 0;
  std::vector<std::uint8_t> data;
  std::size_t len = 0;
};

std::uint32_t hex(const std::string& s) {
  return static_cast<std::uint32_t>(std::stoul(s, nullptr, 16));
}

// "(1600000000.123456)" or with 9 fraction digits, to nanoseconds.
core::TimeNs stamp_ns(const std::string& stamp) {
  const std::size_t dot = stamp.find('.');
  const std::string fraction = stamp.substr(dot + 1, stamp.size() - dot - 2);
  core::TimeNs ns = std::stoll(fraction);
  for (std::size_t k = fraction.size(); k < 9; ++k) ns *= 10;
  return std::stoll(stamp.substr(1, dot - 1)) * core::kNsPerSec + ns;
}

std::optional<std::uint8_t> bus_of(const std::string& interface) {
  for (const CandumpBus& b : kBuses) {
    if (b.interface == interface) return b.bus;
  }
  return std::nullopt;
}

// log2long: "(stamp)  iface  ID  [len]  bytes... 'ascii'" with "[n]" classic and "[nn]" CAN FD,
// "remote request" instead of bytes, and "ERRORFRAME" after an error frame's bytes.
std::vector<Expected> parse_log2long(const std::string& text) {
  std::vector<Expected> frames;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    std::string stamp, interface, id, len;
    in >> stamp >> interface >> id >> len;
    const std::optional<std::uint8_t> bus = bus_of(interface);
    if (!bus) continue;
    Expected e;
    e.time_ns = stamp_ns(stamp);
    e.bus = *bus;
    const std::uint32_t value = hex(id);
    if (id.size() == 8 && (value & 0x20000000) != 0) {
      e.flags |= can::kError;
      e.id = value & 0x1FFFFFFF;
    } else {
      if (id.size() == 8) e.flags |= can::kExtendedId;
      e.id = value;
    }
    if (len.size() == 4) e.flags |= can::kFd;  // "[nn]"
    e.len = std::stoul(len.substr(1, len.size() - 2));
    std::string word;
    if (line.find("remote request") != std::string::npos) {
      e.flags |= can::kRemote;
    } else {
      for (std::size_t k = 0; k < e.len && in >> word; ++k)
        e.data.push_back(static_cast<std::uint8_t>(hex(word)));
    }
    frames.push_back(e);
  }
  return frames;
}

struct AscFrame {
  std::uint8_t bus = 0;
  bool error = false;
  bool fd = false;
  bool brs = false;
  bool esi = false;
  bool remote = false;
  bool extended = false;
  std::uint32_t id = 0;
  std::vector<std::uint8_t> data;
};

// log2asc after its 3 header lines:
//   classic  "ts ch ID[x] Rx d len bytes..." or "ts ch ID[x] Rx r len"
//   CAN FD   "ts CANFD ch Rx ID[x] brs esi dlc len bytes... (bit timing fields)"
//   error    "ts ch ErrorFrame"
std::vector<AscFrame> parse_log2asc(const std::string& text) {
  std::vector<AscFrame> frames;
  std::istringstream lines(text);
  std::string line;
  for (int k = 0; k < 3; ++k) std::getline(lines, line);
  while (std::getline(lines, line)) {
    std::istringstream in(line);
    std::vector<std::string> w;
    for (std::string word; in >> word;) w.push_back(word);
    AscFrame f;
    std::size_t data_begin = 0, len = 0;
    if (w.size() >= 3 && w[2] == "ErrorFrame") {
      f.bus = static_cast<std::uint8_t>(std::stoul(w[1]) - 1);
      f.error = true;
      frames.push_back(f);
      continue;
    }
    std::string id;
    if (w.size() >= 9 && w[1] == "CANFD") {
      f.fd = true;
      f.bus = static_cast<std::uint8_t>(std::stoul(w[2]) - 1);
      id = w[4];
      f.brs = w[5] == "1";
      f.esi = w[6] == "1";
      len = std::stoul(w[8]);
      data_begin = 9;
    } else {
      EXPECT_GE(w.size(), 6u) << line;
      if (w.size() < 6) continue;
      f.bus = static_cast<std::uint8_t>(std::stoul(w[1]) - 1);
      id = w[2];
      f.remote = w[4] == "r";
      len = std::stoul(w[5]);
      data_begin = 6;
    }
    f.extended = id.back() == 'x';
    if (f.extended) id.pop_back();
    f.id = hex(id);
    if (!f.remote) {
      for (std::size_t k = 0; k < len && data_begin + k < w.size(); ++k) {
        f.data.push_back(static_cast<std::uint8_t>(hex(w[data_begin + k])));
      }
    }
    frames.push_back(f);
  }
  return frames;
}

std::vector<can::CanFrame> read_with_reader(const std::string& path, CandumpStats& stats) {
  std::string error;
  auto reader = CandumpReader::open(path, kBuses, error);
  EXPECT_NE(reader, nullptr) << error;
  std::vector<can::CanFrame> frames;
  if (reader == nullptr) return frames;
  can::CanFrame frame;
  while (reader->next(frame) == CandumpReadStatus::kFrame) frames.push_back(frame);
  stats = reader->stats();
  return frames;
}

std::vector<std::uint8_t> bytes_of(const can::CanFrame& f) {
  return {f.bytes().begin(), f.bytes().end()};
}

TEST(CandumpCanUtils, EveryFrameAsLog2longReadsIt) {
  if (!have(kLog2long)) GTEST_SKIP() << kLog2long << " missing (Debian package can-utils)";
  constexpr std::size_t kLines = 3000;
  const Generated g = generate_log(kLines);
  const TempFile log(g.text);
  const TempFile out("");
  ASSERT_TRUE(run(std::string(kLog2long) + " < '" + log.path() + "' > '" + out.path() + "'"));
  const std::vector<Expected> expected = parse_log2long(read_text(out.path()));

  CandumpStats stats;
  const std::vector<can::CanFrame> frames = read_with_reader(log.path(), stats);
  ASSERT_GT(expected.size(), kLines / 2);
  ASSERT_EQ(frames.size(), expected.size());
  ASSERT_EQ(g.raw_dlc.size(), expected.size());
  const auto fd_flag_bits =
      static_cast<std::uint8_t>(can::kBitRateSwitch | can::kErrorStateIndicator);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const can::CanFrame& f = frames[k];
    const Expected& e = expected[k];
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(f.time_ns, e.time_ns);
    EXPECT_EQ(f.bus, e.bus);
    EXPECT_EQ(f.id, e.id);
    EXPECT_EQ(f.flags & ~fd_flag_bits, e.flags);  // BRS/ESI: log2long shows neither
    EXPECT_EQ(f.len, e.len);
    if (!f.remote()) {
      EXPECT_EQ(bytes_of(f), e.data);
    }
    EXPECT_EQ(f.raw_dlc, g.raw_dlc[k]);  // log2long ignores "_<dlc>"; the generator knows it
  }
  EXPECT_EQ(stats.lines, kLines);
  EXPECT_EQ(stats.unknown_interface, kLines - frames.size());
  EXPECT_EQ(stats.malformed + stats.too_long + stats.comments, 0u);
  EXPECT_EQ(stats.frames_tx, g.tx_lines);
}

TEST(CandumpCanUtils, ChannelsAndFdFlagsAsLog2ascReadsThem) {
  if (!have(kLog2asc)) GTEST_SKIP() << kLog2asc << " missing (Debian package can-utils)";
  const Generated g = generate_log(3000);
  const TempFile log(g.text);
  const TempFile out("");
  ASSERT_TRUE(run(std::string(kLog2asc) + " -I '" + log.path() + "' -O '" + out.path() +
                  "' can0 can1 vcan10"));
  const std::vector<AscFrame> expected = parse_log2asc(read_text(out.path()));

  CandumpStats stats;
  const std::vector<can::CanFrame> frames = read_with_reader(log.path(), stats);
  ASSERT_EQ(frames.size(), expected.size());
  std::size_t fd_frames = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const can::CanFrame& f = frames[k];
    const AscFrame& e = expected[k];
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(f.bus, e.bus);
    EXPECT_EQ(f.error(), e.error);
    if (e.error) continue;  // log2asc prints no more of an error frame
    EXPECT_EQ(f.id, e.id);
    EXPECT_EQ(f.extended(), e.extended);
    EXPECT_EQ(f.fd(), e.fd);
    EXPECT_EQ((f.flags & can::kBitRateSwitch) != 0, e.brs);
    EXPECT_EQ((f.flags & can::kErrorStateIndicator) != 0, e.esi);
    EXPECT_EQ(f.remote(), e.remote);
    if (!f.remote()) {
      EXPECT_EQ(bytes_of(f), e.data);
    }
    fd_frames += f.fd() ? 1 : 0;
  }
  EXPECT_GT(fd_frames, 100u);
}

// can-utils masks or truncates what the reader rejects, so its lenience is no truth for these:
// pinned here so that the stricter rules in candump_line.hpp stay a documented choice.
TEST(CandumpCanUtils, Log2longIsLaxerThanTheReader) {
  if (!have(kLog2long)) GTEST_SKIP() << kLog2long << " missing (Debian package can-utils)";
  const TempFile log(
      "(1.000000) can0 FFF#00\n"
      "(1.000000) can0 123#112233445566778899\n"
      "(1.000000) can0 123##000112233445566778899AABBCC\n");
  const TempFile out("");
  ASSERT_TRUE(run(std::string(kLog2long) + " < '" + log.path() + "' > '" + out.path() + "'"));
  const std::vector<Expected> lax = parse_log2long(read_text(out.path()));
  ASSERT_EQ(lax.size(), 3u);
  EXPECT_EQ(lax[0].id, 0x7FFu);  // id masked to 11 bits
  EXPECT_EQ(lax[1].len, 8u);     // ninth byte dropped
  EXPECT_EQ(lax[2].len, 13u);    // no CAN FD length has 13 bytes

  CandumpStats stats;
  EXPECT_TRUE(read_with_reader(log.path(), stats).empty());
  EXPECT_EQ(stats.malformed, 3u);
}

}  // namespace
}  // namespace lrodom::drivers::capture
