// CandumpReader over whole logs: bus mapping, every kind of skipped line counted with its line
// number, good lines between bad ones kept, progress, and open-time errors.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "drivers/capture/candump_reader.hpp"
#include "temp_file.hpp"

namespace lrodom::drivers::capture {
namespace {

using test::TempFile;

constexpr CandumpBus kTwoBuses[] = {{"can0", 0}, {"can1", 1}};

// `text` must outlive the reader, which reads it in place.
std::unique_ptr<CandumpReader> open_text(const std::string& text,
                                         std::span<const CandumpBus> buses) {
  std::string error;
  auto reader = CandumpReader::open(fmemopen(const_cast<char*>(text.data()), text.size(), "rb"),
                                    "log", buses, error);
  EXPECT_NE(reader, nullptr) << error;
  return reader;
}

std::vector<can::CanFrame> read_frames(CandumpReader& reader) {
  std::vector<can::CanFrame> frames;
  can::CanFrame frame;
  while (reader.next(frame) == CandumpReadStatus::kFrame) frames.push_back(frame);
  return frames;
}

TEST(CandumpReader, MapsInterfacesToBusesAndCountsEverySkip) {
  const std::string text =
      "# recorded on the test rig\n"                 // 1 comment
      "(1600000000.000001)  can0 123#11\n"           // 2 frame, bus 0
      "(1600000000.000002)  can1 00000456#2233 T\n"  // 3 frame, bus 1, tx
      "(1600000000.000003)  can2 123#11\n"           // 4 unknown interface
      "(1600000000.000004)  can0 123#1G\n"           // 5 bad hex digit in data
      "\n"                                           // 6 blank: a comment
      "(1600000000.000005)  can0 " +
      std::string(600, '0') +
      "\n"                                   // 7 too long
      "(1600000000.0000060) can1 123#11\n"   // 8 7-digit fraction
      "(1600000000.000007)  can1 7FF#R R\n"  // 9 frame, bus 1
      "(1600000000.000008)  can9 123#11\n"   // 10 unknown interface
      "(1600000000.000009)  can0 123##0" +
      std::string(26, 'A');  // 11 FD length 13, no '\n'
  auto reader = open_text(text, kTwoBuses);
  ASSERT_NE(reader, nullptr);
  const std::vector<can::CanFrame> frames = read_frames(*reader);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].bus, 0);
  EXPECT_EQ(frames[0].time_ns, 1'600'000'000'000'001'000);
  EXPECT_EQ(frames[1].bus, 1);
  EXPECT_EQ(frames[1].id, 0x456u);
  EXPECT_EQ(frames[2].bus, 1);
  EXPECT_TRUE(frames[2].remote());

  const CandumpStats& s = reader->stats();
  EXPECT_EQ(s.lines, 11u);
  EXPECT_EQ(s.frames, 3u);
  EXPECT_EQ(s.frames_tx, 1u);
  EXPECT_EQ(s.comments, 2u);
  EXPECT_EQ(s.too_long, 1u);
  EXPECT_EQ(s.unknown_interface, 2u);
  EXPECT_EQ(s.malformed, 3u);
  EXPECT_EQ(s.malformed_by_reason[static_cast<std::size_t>(CandumpLineStatus::kBadHexInData)], 1u);
  EXPECT_EQ(reader->line_number(), 11u);
  EXPECT_EQ(to_string(s),
            "lines=11 frames=3 frames_tx=1 comments=2 too_long=1 malformed=3 "
            "[timestamp fraction has neither 6 nor 9 digits=1, bad hex digit in data=1, "
            "not a valid CAN FD length=1] unknown_interface=2 (first 'can2' at line 4) "
            "(line 5: bad hex digit in data; line 7: line too long; line 8: timestamp fraction "
            "has neither 6 nor 9 digits; line 11: not a valid CAN FD length)");
}

TEST(CandumpReader, EmptyTableAcceptsEveryInterfaceAsBusZero) {
  const std::string text =
      "(1.000000) can0 123#\n(1.000000) vcan7 123#\n(1.000000) a-very-long-interface-name 1#\n"
      "(1.000000) a-very-long-interface-name 123#\n";
  auto reader = open_text(text, {});
  ASSERT_NE(reader, nullptr);
  const std::vector<can::CanFrame> frames = read_frames(*reader);
  ASSERT_EQ(frames.size(), 3u);
  for (const can::CanFrame& f : frames) EXPECT_EQ(f.bus, 0);
  EXPECT_EQ(reader->stats().malformed, 1u);
  EXPECT_EQ(reader->stats().unknown_interface, 0u);
}

TEST(CandumpReader, SeveralInterfacesMayShareABus) {
  constexpr CandumpBus kBuses[] = {{"can0", 3}, {"vcan0", 3}, {"can1", 0}};
  const std::string text =
      "(1.000000) vcan0 123#\n(1.000000) can1 123#\n(1.000000) can0 1#\n(1.000000) can0 123#\n";
  auto reader = open_text(text, kBuses);
  ASSERT_NE(reader, nullptr);
  const std::vector<can::CanFrame> frames = read_frames(*reader);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].bus, 3);
  EXPECT_EQ(frames[1].bus, 0);
  EXPECT_EQ(frames[2].bus, 3);
}

TEST(CandumpReader, GoodLinesBetweenBadOnesAreKept) {
  const std::vector<std::string> bad = {
      "(1.000000 can0 123#00",
      "(1.000000) can0 1234#00",
      "(1.000000) can0 123#0",
      "(1.000000) can0 123#112233445566778899",
      "(1.0000000) can0 123#00",
      "(1.000000) can0 123##X00",
      "(1.000000)",
      "(1.000000) can0 800#00",
      "(1.000000) can0 123#00 Q",
      std::string(5000, '('),
      "(1.000000) can0 123#R9",
      "(1.000000) can0 123#11223344556677_E",
  };
  std::string text;
  for (std::size_t k = 0; k < bad.size(); ++k) {
    text += bad[k] + "\n";
    text += "(" + std::to_string(k) + ".000000) can0 " + std::to_string(100 + k) + "#" +
            std::string(2 * (k % 9), '5') + "\n";
  }
  auto reader = open_text(text, kTwoBuses);
  ASSERT_NE(reader, nullptr);
  const std::vector<can::CanFrame> frames = read_frames(*reader);
  ASSERT_EQ(frames.size(), bad.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].time_ns, static_cast<core::TimeNs>(k) * core::kNsPerSec);
    EXPECT_EQ(frames[k].id, 0x100u + (k / 10) * 0x10 + k % 10);
    EXPECT_EQ(frames[k].len, k % 9);
  }
  const CandumpStats& s = reader->stats();
  EXPECT_EQ(s.malformed + s.too_long, bad.size());
  ASSERT_EQ(s.problem_count, CandumpStats::kMaxProblems);
  for (std::size_t k = 0; k < s.problem_count; ++k) {
    EXPECT_EQ(s.first_problems[k].line, 2 * k + 1);
  }
  EXPECT_EQ(s.first_problems[0].status, CandumpLineStatus::kBadTimestamp);
  EXPECT_EQ(s.first_problems[6].status, CandumpLineStatus::kMissingInterface);
  EXPECT_NE(to_string(s).find("; ...)"), std::string::npos);
}

TEST(CandumpReader, ProgressFromAFile) {
  std::string text;
  for (int k = 0; k < 5000; ++k) text += "(1600000000.000000)  can0 123#1122334455667788\n";
  const TempFile log(text);
  std::string error;
  auto reader = CandumpReader::open(log.path(), {}, error);
  ASSERT_NE(reader, nullptr) << error;
  EXPECT_EQ(reader->file_size(), text.size());
  EXPECT_EQ(reader->bytes_consumed(), 0u);
  can::CanFrame frame;
  std::uint64_t previous = 0;
  std::size_t frames = 0;
  while (reader->next(frame) == CandumpReadStatus::kFrame) {
    ++frames;
    EXPECT_EQ(reader->bytes_consumed(), previous + 47);
    previous = reader->bytes_consumed();
  }
  EXPECT_EQ(frames, 5000u);
  EXPECT_EQ(reader->bytes_consumed(), text.size());
  EXPECT_EQ(reader->next(frame), CandumpReadStatus::kEnd);
}

TEST(CandumpReader, StreamThatCannotSeekHasNoSize) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string text = "(1.000000) can0 123#00\n";
  ASSERT_EQ(::write(fds[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  ::close(fds[1]);
  std::string error;
  auto reader = CandumpReader::open(::fdopen(fds[0], "rb"), "pipe", {}, error);
  ASSERT_NE(reader, nullptr) << error;
  EXPECT_EQ(reader->file_size(), 0u);
  EXPECT_EQ(read_frames(*reader).size(), 1u);
  EXPECT_EQ(reader->bytes_consumed(), text.size());
}

TEST(CandumpReader, ReadErrorEndsTheLog) {
  std::string error;
  auto reader = CandumpReader::open("/", {}, error);  // fopen accepts a directory
  ASSERT_NE(reader, nullptr) << error;
  can::CanFrame frame;
  EXPECT_EQ(reader->next(frame), CandumpReadStatus::kError);
  EXPECT_EQ(reader->error(), "/: line 1: Is a directory");
  EXPECT_EQ(reader->next(frame), CandumpReadStatus::kError);
}

TEST(CandumpReader, MissingFile) {
  std::string error;
  EXPECT_EQ(CandumpReader::open("/nonexistent/x.log", {}, error), nullptr);
  EXPECT_EQ(error, "/nonexistent/x.log: No such file or directory");
}

TEST(CandumpReader, BadBusTables) {
  struct Case {
    std::vector<CandumpBus> buses;
    const char* error;
  };
  const std::vector<Case> cases = {
      {{{"can0", 0}, {"", 1}}, "buses[1].interface: '' is not 1 to 15 characters long"},
      {{{"sixteen-chars-ab", 0}},
       "buses[0].interface: 'sixteen-chars-ab' is not 1 to 15 characters long"},
      {{{"can 0", 0}}, "buses[0].interface: 'can 0' contains white space"},
      {{{"can0", 0}, {"can1", 1}, {"can0", 2}}, "buses[2].interface: 'can0' appears twice"},
      {std::vector<CandumpBus>(9, {"can0", 0}), "buses: 9 entries, at most 8 allowed"},
  };
  for (const Case& c : cases) {
    std::string error;
    const std::string text = "(1.000000) can0 123#00\n";
    EXPECT_EQ(CandumpReader::open(fmemopen(const_cast<char*>(text.data()), text.size(), "rb"),
                                  "log", c.buses, error),
              nullptr);
    EXPECT_EQ(error, c.error);
  }
  constexpr CandumpBus kFifteen[] = {{"fifteen-chars-a", 0}};
  const std::string text = "(1.000000) fifteen-chars-a 123#00\n";
  auto reader = open_text(text, kFifteen);
  ASSERT_NE(reader, nullptr);
  EXPECT_EQ(read_frames(*reader).size(), 1u);
}

}  // namespace
}  // namespace lrodom::drivers::capture
