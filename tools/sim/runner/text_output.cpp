#include "tools/sim/runner/text_output.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace lrodom::sim {

TextOutput::TextOutput(std::string path) : path_(std::move(path)) {
  file_.reset(std::fopen(path_.c_str(), "w"));
  if (!file_) throw std::runtime_error(path_ + ": " + std::strerror(errno));
}

void TextOutput::print(const char* format, ...) noexcept {
  if (!file_) return;
  va_list args;
  va_start(args, format);
  if (std::vfprintf(file_.get(), format, args) < 0) write_failed_ = true;
  va_end(args);
}

void TextOutput::close() {
  if (const char* why = finish_file(file_)) throw std::runtime_error(path_ + ": " + why);
  if (write_failed_) throw std::runtime_error(path_ + ": write failed");
}

}  // namespace lrodom::sim
