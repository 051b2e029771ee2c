// LineReader against a plain split of the same bytes, at buffer sizes that put line ends on
// every position of a refill, plus long lines, missing final newlines and read errors.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "drivers/capture/line_reader.hpp"

namespace lrodom::drivers::capture {
namespace {

struct Read {
  LineStatus status;
  std::string line;
  std::uint64_t number;
  std::uint64_t consumed;
  bool operator==(const Read&) const = default;
};

std::ostream& operator<<(std::ostream& os, const Read& r) {
  return os << "{" << static_cast<int>(r.status) << " '" << r.line << "' " << r.number << " "
            << r.consumed << "}";
}

std::vector<Read> read_all(std::string text, std::size_t max_line, std::size_t buffer_size) {
  std::vector<Read> reads;
  std::FILE* file =
      text.empty() ? std::fopen("/dev/null", "rb") : fmemopen(text.data(), text.size(), "rb");
  if (file == nullptr) return reads;
  LineReader reader(file, max_line, buffer_size);
  for (;;) {
    std::string_view line;
    const LineStatus status = reader.next(line);
    if (status == LineStatus::kEnd || status == LineStatus::kError) break;
    reads.push_back({status, std::string(line), reader.line_number(), reader.bytes_consumed()});
  }
  std::fclose(file);
  return reads;
}

// The same split written the obvious way over the whole text in memory.
std::vector<Read> expected_reads(const std::string& text, std::size_t max_line) {
  std::vector<Read> reads;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    const bool has_newline = end != std::string::npos;
    if (!has_newline) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    begin = has_newline ? end + 1 : end;
    const bool too_long = line.size() > max_line;
    reads.push_back({too_long ? LineStatus::kTooLong : LineStatus::kLine, too_long ? "" : line,
                     reads.size() + 1, begin});
  }
  return reads;
}

TEST(LineReader, SplitsLikeAPlainSplit) {
  const std::string text = "(1.000000) can0 123#00\n\n# comment\r\nshort\nlast line no newline";
  EXPECT_EQ(read_all(text, 64, 1 << 16), expected_reads(text, 64));
}

TEST(LineReader, EmptyStream) { EXPECT_TRUE(read_all("", 16, 64).empty()); }

TEST(LineReader, OnlyNewlines) {
  const std::vector<Read> reads = read_all("\n\n", 16, 64);
  ASSERT_EQ(reads.size(), 2u);
  EXPECT_EQ(reads[1], (Read{LineStatus::kLine, "", 2, 2}));
}

TEST(LineReader, LineOfExactlyTheMaximum) {
  const std::string text = std::string(10, 'a') + "\n" + std::string(11, 'b') + "\n";
  const std::vector<Read> reads = read_all(text, 10, 11);
  ASSERT_EQ(reads.size(), 2u);
  EXPECT_EQ(reads[0], (Read{LineStatus::kLine, std::string(10, 'a'), 1, 11}));
  EXPECT_EQ(reads[1], (Read{LineStatus::kTooLong, "", 2, 23}));
}

TEST(LineReader, HugeLineCostsNoMemoryAndLinesAroundItSurvive) {
  const std::string text = "before\n" + std::string(1'000'000, 'x') + "\nafter";
  const std::vector<Read> reads = read_all(text, 16, 64);
  ASSERT_EQ(reads.size(), 3u);
  EXPECT_EQ(reads[0], (Read{LineStatus::kLine, "before", 1, 7}));
  EXPECT_EQ(reads[1], (Read{LineStatus::kTooLong, "", 2, 1'000'008}));
  EXPECT_EQ(reads[2], (Read{LineStatus::kLine, "after", 3, text.size()}));
}

TEST(LineReader, HugeLastLineWithoutNewline) {
  const std::string text = "a\n" + std::string(100, 'x');
  EXPECT_EQ(read_all(text, 16, 32), expected_reads(text, 16));
}

// Every buffer size from the smallest allowed up, over lines of every length around the
// maximum, so each line end falls on every offset of a refill at some size.
TEST(LineReader, EveryBufferBoundary) {
  constexpr std::size_t kMax = 12;
  std::string text;
  for (std::size_t n = 0; n < 40; ++n) {
    text += std::string(n % (kMax + 4), static_cast<char>('a' + n % 26));
    text += (n % 7 == 3) ? "\r\n" : "\n";
  }
  text += "tail";
  const std::vector<Read> expected = expected_reads(text, kMax);
  for (std::size_t size = kMax + 1; size < 3 * kMax; ++size) {
    EXPECT_EQ(read_all(text, kMax, size), expected) << "buffer size " << size;
  }
}

TEST(LineReader, ReadErrorIsReportedAndSticks) {
  std::FILE* dir = std::fopen("/", "rb");  // opening a directory works; reading it fails
  ASSERT_NE(dir, nullptr);
  LineReader reader(dir, 16);
  std::string_view line;
  EXPECT_EQ(reader.next(line), LineStatus::kError);
  EXPECT_EQ(reader.next(line), LineStatus::kError);
  EXPECT_EQ(reader.line_number(), 0u);
  std::fclose(dir);
}

}  // namespace
}  // namespace lrodom::drivers::capture
