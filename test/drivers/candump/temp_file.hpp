#pragma once
// A uniquely named file under GoogleTest's temporary directory, removed when the test is done,
// for tests that hand a path to the reader or to can-utils.

#include <string>
#include <string_view>

namespace lrodom::drivers::capture::test {

class TempFile {
 public:
  explicit TempFile(std::string_view contents);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The whole file, or an empty string when it cannot be read.
std::string read_text(const std::string& path);

}  // namespace lrodom::drivers::capture::test
