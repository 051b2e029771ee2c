#pragma once
// Splits a stream into lines through one buffer allocated at construction, so reading a text log
// allocates nothing per line and a line of any length costs bounded memory: a line longer than
// the maximum is consumed up to its '\n' and reported as too long, its bytes never stored.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string_view>

namespace lrodom::drivers::capture {

enum class LineStatus : std::uint8_t {
  kLine,     // `line` holds one line without its '\n' (the last line of a file may lack one)
  kTooLong,  // a line longer than max_line_length was skipped; `line` is empty
  kEnd,
  kError,  // fread failed (errno says why); later calls return kError again
};

class LineReader {
 public:
  // Does not own `file`. The buffer holds max_line_length + 1 bytes at least, more for fewer
  // fread calls.
  LineReader(std::FILE* file, std::size_t max_line_length, std::size_t buffer_size = 1 << 16);

  // `line` points into the buffer and stays valid until the next call.
  LineStatus next(std::string_view& line) noexcept;

  // Lines returned so far (kLine and kTooLong), so the 1-based number of the last one.
  std::uint64_t line_number() const noexcept { return line_number_; }
  // Bytes of the stream behind the lines returned so far, newlines included.
  std::uint64_t bytes_consumed() const noexcept { return bytes_consumed_; }

 private:
  // Moves the unread bytes to the front and reads more; false at the end of the stream or on
  // an error.
  bool refill() noexcept;
  LineStatus take(std::size_t length, std::size_t consumed, std::string_view& line) noexcept;

  std::FILE* file_;
  std::size_t max_line_length_;
  std::size_t capacity_;
  std::unique_ptr<char[]> buffer_;
  std::size_t begin_ = 0;  // unread bytes are [begin_, end_)
  std::size_t end_ = 0;
  bool skipping_ = false;  // inside a too-long line whose start was discarded
  bool eof_ = false;
  bool error_ = false;
  std::uint64_t line_number_ = 0;
  std::uint64_t bytes_consumed_ = 0;
};

}  // namespace lrodom::drivers::capture
