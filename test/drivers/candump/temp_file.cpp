#include "temp_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace lrodom::drivers::capture::test {

TempFile::TempFile(std::string_view contents) {
  std::string pattern = ::testing::TempDir() + "lrodom_candump_XXXXXX";
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) {
    ADD_FAILURE() << "mkstemp " << pattern << " failed";
    return;
  }
  path_ = pattern;
  std::FILE* file = ::fdopen(fd, "wb");
  if (file == nullptr) {
    ::close(fd);
    ADD_FAILURE() << "fdopen " << path_ << " failed";
    return;
  }
  if (std::fwrite(contents.data(), 1, contents.size(), file) != contents.size()) {
    ADD_FAILURE() << "cannot write " << path_;
  }
  std::fclose(file);
}

TempFile::~TempFile() {
  if (!path_.empty()) std::remove(path_.c_str());
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

}  // namespace lrodom::drivers::capture::test
