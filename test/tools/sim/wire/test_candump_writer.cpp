#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "drivers/capture/candump_line.hpp"
#include "tools/sim/wire/candump_writer.hpp"

namespace lrodom::sim {
namespace {

using drivers::can::CanFrame;
using drivers::capture::CandumpLine;
using drivers::capture::CandumpLineStatus;
using drivers::capture::parse_candump_line;

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "sim_wire_" + name; }

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

CanFrame frame(core::TimeNs t, std::uint32_t id, std::vector<std::uint8_t> data,
               std::uint8_t flags = 0) {
  CanFrame f;
  f.time_ns = t;
  f.id = id;
  f.flags = flags;
  f.len = static_cast<std::uint8_t>(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) f.data[i] = data[i];
  return f;
}

// A standard, an extended, a remote, an empty, an 8-byte with raw DLC 12, and a time whose
// nanoseconds must be cut, not rounded, to microseconds (as a timeval holds them).
std::vector<CanFrame> sample_frames() {
  std::vector<CanFrame> frames{
      frame(1'700'000'000'123'456'000, 0x123, {0xDE, 0xAD, 0xBE, 0xEF}),
      frame(1'700'000'000'123'457'999, 0x1234567, {0x01}, drivers::can::kExtendedId),
      frame(1'700'000'001'000'000'000, 0x401, {0, 0, 0, 0}, drivers::can::kRemote),
      frame(5'000, 0x005, {}),
      frame(1'700'000'002'000'001'000, 0x7FF, {0, 0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77})};
  frames.back().raw_dlc = 12;
  return frames;
}

void write_sample(const std::string& path) {
  std::string error;
  auto writer = CandumpWriter::open(path, error);
  ASSERT_TRUE(writer) << error;
  for (const CanFrame& f : sample_frames()) ASSERT_TRUE(writer->write(f)) << writer->error();
  ASSERT_TRUE(writer->close()) << writer->error();
}

TEST(CandumpWriter, LinesAreCandumpsFormat) {
  const std::string path = temp_path("format.log");
  write_sample(path);
  EXPECT_EQ(read_lines(path), (std::vector<std::string>{
                                  "(1700000000.123456) can0 123#DEADBEEF",
                                  "(1700000000.123457) can0 01234567#01",
                                  "(1700000001.000000) can0 401#R4",
                                  "(0000000000.000005) can0 005#",
                                  "(1700000002.000001) can0 7FF#0011223344556677_C",
                              }));
}

TEST(CandumpWriter, ProjectParserReadsBackEveryFrame) {
  const std::string path = temp_path("parse.log");
  write_sample(path);
  const std::vector<std::string> lines = read_lines(path);
  const std::vector<CanFrame> frames = sample_frames();
  ASSERT_EQ(lines.size(), frames.size());
  for (std::size_t i = 0; i < lines.size(); ++i) {
    CandumpLine parsed;
    ASSERT_EQ(parse_candump_line(lines[i], parsed), CandumpLineStatus::kFrame) << lines[i];
    EXPECT_EQ(parsed.interface, "can0");
    EXPECT_EQ(parsed.frame.time_ns, frames[i].time_ns / 1000 * 1000) << lines[i];
    EXPECT_EQ(parsed.frame.id, frames[i].id);
    EXPECT_EQ(parsed.frame.flags, frames[i].flags);
    EXPECT_EQ(parsed.frame.len, frames[i].len);
    EXPECT_EQ(parsed.frame.raw_dlc, frames[i].raw_dlc);
    if (!frames[i].remote()) {
      for (std::size_t k = 0; k < frames[i].len; ++k)
        EXPECT_EQ(parsed.frame.data[k], frames[i].data[k]);
    }
  }
}

TEST(CandumpWriter, CanUtilsLog2longReadsTheLog) {
  if (access("/usr/bin/log2long", X_OK) != 0) GTEST_SKIP() << "can-utils' log2long not installed";
  const std::string path = temp_path("log2long.log");
  write_sample(path);
  const std::string command = "/usr/bin/log2long < '" + path + "'";
  std::FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  ASSERT_EQ(pclose(pipe), 0);
  // log2long prints each frame with its timestamp, interface, id, [length] and bytes; compare
  // those fields and leave out its ASCII column.
  std::istringstream in(output);
  std::vector<std::string> got;
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line.substr(0, line.find('\'')));
    std::string word;
    std::string joined;
    while (fields >> word) joined += (joined.empty() ? "" : " ") + word;
    got.push_back(joined);
  }
  EXPECT_EQ(got, (std::vector<std::string>{
                     "(1700000000.123456) can0 123 [4] DE AD BE EF",
                     "(1700000000.123457) can0 01234567 [1] 01",
                     "(1700000001.000000) can0 401 [4] remote request",
                     "(0000000000.000005) can0 005 [0]",
                     "(1700000002.000001) can0 7FF [8] 00 11 22 33 44 55 66 77",
                 }));
}

TEST(CandumpWriter, SameFramesGiveIdenticalFiles) {
  const std::string a = temp_path("same_a.log");
  const std::string b = temp_path("same_b.log");
  write_sample(a);
  write_sample(b);
  EXPECT_EQ(read_lines(a), read_lines(b));
}

TEST(CandumpWriter, RefusesFramesTheLogCannotHold) {
  std::string error;
  EXPECT_FALSE(CandumpWriter::open(temp_path("x.log"), error, "a name far too long"));
  EXPECT_NE(error.find("interface name"), std::string::npos);
  EXPECT_FALSE(CandumpWriter::open("/nonexistent-dir/x.log", error));
  EXPECT_EQ(error.rfind("/nonexistent-dir/x.log: cannot create", 0), 0u) << error;

  auto writer = CandumpWriter::open(temp_path("refuse.log"), error);
  ASSERT_TRUE(writer) << error;
  EXPECT_FALSE(writer->write(frame(0, 0x800, {1})));
  EXPECT_NE(writer->error().find("id too large"), std::string_view::npos);
  EXPECT_FALSE(writer->write(frame(-1, 0x1, {1})));
  EXPECT_FALSE(writer->write(frame(0, 0x1, {1}, drivers::can::kFd)));
  CanFrame nine = frame(0, 0x1, {1, 2, 3, 4, 5, 6, 7, 8});
  nine.len = 9;
  EXPECT_FALSE(writer->write(nine));
  EXPECT_TRUE(writer->close());
}

}  // namespace
}  // namespace lrodom::sim
