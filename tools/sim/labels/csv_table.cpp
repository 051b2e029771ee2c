#include "tools/sim/labels/csv_table.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lrodom::sim {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

CsvTable::CsvTable(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": " + std::strerror(errno));
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": no header line");
  header_ = split(line);
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    rows_.push_back(split(line));
    if (rows_.back().size() != header_.size()) {
      throw std::runtime_error(path + ": line " + std::to_string(n) + ": " +
                               std::to_string(rows_.back().size()) + " cells, the header has " +
                               std::to_string(header_.size()));
    }
  }
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  throw std::runtime_error(path_ + ": no column '" + name + "'");
}

const std::string& CsvTable::at(std::size_t row, const std::string& name) const {
  return rows_.at(row).at(column(name));
}

double CsvTable::number(std::size_t row, const std::string& name) const {
  const std::string& cell = at(row, name);
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0') {
    throw std::runtime_error(path_ + ": line " + std::to_string(row + 2) + ": " + name + ": '" +
                             cell + "' is not a number");
  }
  return v;
}

long long CsvTable::integer(std::size_t row, const std::string& name) const {
  const std::string& cell = at(row, name);
  char* end = nullptr;
  const long long v = std::strtoll(cell.c_str(), &end, 10);
  if (cell.empty() || *end != '\0') {
    throw std::runtime_error(path_ + ": line " + std::to_string(row + 2) + ": " + name + ": '" +
                             cell + "' is not an integer");
  }
  return v;
}

}  // namespace lrodom::sim
