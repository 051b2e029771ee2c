#pragma once
// A text file the runner streams lines into (labels, ground truth): printf formatting, which is
// deterministic for a given C library, and errors as exceptions naming the file, since a run
// that cannot write its output has nothing left to do.

#include <cstdarg>
#include <string>

#include "tools/sim/wire/output_file.hpp"

namespace lrodom::sim {

class TextOutput {
 public:
  // Creates (truncates) the file; throws std::runtime_error "<path>: <reason>" on failure.
  explicit TextOutput(std::string path);

  // Appends printf-formatted text. A failed write shows at close().
  void print(const char* format, ...) noexcept __attribute__((format(printf, 2, 3)));

  // Flushes and closes; throws std::runtime_error "<path>: <reason>" when that or an earlier
  // write failed.
  void close();

  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  OutputFile file_;
  bool write_failed_ = false;
};

}  // namespace lrodom::sim
