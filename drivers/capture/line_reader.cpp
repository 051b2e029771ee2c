#include "drivers/capture/line_reader.hpp"

#include <algorithm>
#include <cstring>

namespace lrodom::drivers::capture {

LineReader::LineReader(std::FILE* file, std::size_t max_line_length, std::size_t buffer_size)
    : file_(file),
      max_line_length_(max_line_length),
      capacity_(std::max(buffer_size, max_line_length + 1)),
      buffer_(std::make_unique_for_overwrite<char[]>(capacity_)) {}

LineStatus LineReader::take(std::size_t length, std::size_t consumed,
                            std::string_view& line) noexcept {
  const char* start = buffer_.get() + begin_;
  begin_ += consumed;
  bytes_consumed_ += consumed;
  ++line_number_;
  if (skipping_ || length > max_line_length_) {
    skipping_ = false;
    line = {};
    return LineStatus::kTooLong;
  }
  line = {start, length};
  return LineStatus::kLine;
}

LineStatus LineReader::next(std::string_view& line) noexcept {
  if (error_) return LineStatus::kError;
  for (;;) {
    const std::size_t pending = end_ - begin_;
    const void* newline = std::memchr(buffer_.get() + begin_, '\n', pending);
    if (newline != nullptr) {
      const auto length =
          static_cast<std::size_t>(static_cast<const char*>(newline) - (buffer_.get() + begin_));
      return take(length, length + 1, line);
    }
    if (!skipping_ && pending > max_line_length_) skipping_ = true;
    if (skipping_) {  // drop what is buffered of the long line; it counts as consumed
      bytes_consumed_ += pending;
      begin_ = end_ = 0;
    }
    if (eof_) {
      if (skipping_ || end_ > begin_) return take(end_ - begin_, end_ - begin_, line);
      return LineStatus::kEnd;
    }
    if (!refill()) {
      if (error_) return LineStatus::kError;
      eof_ = true;
    }
  }
}

bool LineReader::refill() noexcept {
  const std::size_t pending = end_ - begin_;
  if (begin_ != 0 && pending != 0) std::memmove(buffer_.get(), buffer_.get() + begin_, pending);
  begin_ = 0;
  end_ = pending;
  const std::size_t n = std::fread(buffer_.get() + end_, 1, capacity_ - end_, file_);
  end_ += n;
  if (n == 0 && std::ferror(file_) != 0) error_ = true;
  return n != 0;
}

}  // namespace lrodom::drivers::capture
