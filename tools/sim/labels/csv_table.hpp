#pragma once
// A comma-separated file with a header line, read whole, its cells looked up by column name: the
// simulator's label files, read back by the benches and the tests. No quoting (the writers never
// put a comma or a quote in a cell).

#include <cstddef>
#include <string>
#include <vector>

namespace lrodom::sim {

class CsvTable {
 public:
  // Throws std::runtime_error "<path>: <reason>" when the file cannot be read, has no header, or
  // a row has another number of cells than the header ("<path>: line <n>: ...").
  explicit CsvTable(const std::string& path);

  std::size_t size() const noexcept { return rows_.size(); }
  // Throws std::runtime_error naming the file and the column when there is no such column.
  std::size_t column(const std::string& name) const;
  const std::string& at(std::size_t row, const std::string& name) const;
  // The cell as a number; throws std::runtime_error naming file, line and column when it is not
  // one.
  double number(std::size_t row, const std::string& name) const;
  long long integer(std::size_t row, const std::string& name) const;

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace lrodom::sim
