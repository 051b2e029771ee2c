#pragma once
// The files the simulator writes: owned FILE handles, and one way to finish them that reports
// what went wrong (a full disk shows at the flush, not at the last write).

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace lrodom::sim {

struct FileCloser {
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};
using OutputFile = std::unique_ptr<std::FILE, FileCloser>;

// Flushes and closes `file`; nullptr on success, else why it failed.
inline const char* finish_file(OutputFile& file) noexcept {
  if (!file) return "closed twice";
  const bool flushed = std::fflush(file.get()) == 0;
  const int flush_errno = errno;
  const bool closed = std::fclose(file.release()) == 0;
  if (!flushed) return std::strerror(flush_errno);
  if (!closed) return std::strerror(errno);
  return nullptr;
}

}  // namespace lrodom::sim
