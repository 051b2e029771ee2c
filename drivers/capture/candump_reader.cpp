#include "drivers/capture/candump_reader.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace lrodom::drivers::capture {
namespace {

// "buses[2].interface: ..." for the first bad entry of the table, or empty when it is good.
std::string check_buses(std::span<const CandumpBus> buses) {
  if (buses.size() > CandumpReader::kMaxBuses) {
    return "buses: " + std::to_string(buses.size()) + " entries, at most " +
           std::to_string(CandumpReader::kMaxBuses) + " allowed";
  }
  for (std::size_t k = 0; k < buses.size(); ++k) {
    const std::string_view name = buses[k].interface;
    const std::string key = "buses[" + std::to_string(k) + "].interface: ";
    if (name.empty() || name.size() > kMaxInterfaceName) {
      return key + "'" + std::string(name) + "' is not 1 to " + std::to_string(kMaxInterfaceName) +
             " characters long";
    }
    if (name.find_first_of(" \t\r\n") != std::string_view::npos) {
      return key + "'" + std::string(name) + "' contains white space";
    }
    for (std::size_t j = 0; j < k; ++j) {
      if (buses[j].interface == name) return key + "'" + std::string(name) + "' appears twice";
    }
  }
  return {};
}

}  // namespace

std::unique_ptr<CandumpReader> CandumpReader::open(const std::string& path,
                                                   std::span<const CandumpBus> buses,
                                                   std::string& error) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    error = path + ": " + std::strerror(errno);
    return nullptr;
  }
  return open(file, path, buses, error);
}

std::unique_ptr<CandumpReader> CandumpReader::open(std::FILE* file, std::string_view name,
                                                   std::span<const CandumpBus> buses,
                                                   std::string& error) {
  error = check_buses(buses);
  if (!error.empty()) {
    std::fclose(file);
    return nullptr;
  }
  std::array<BusEntry, kMaxBuses> entries{};
  for (std::size_t k = 0; k < buses.size(); ++k) {
    std::copy(buses[k].interface.begin(), buses[k].interface.end(), entries[k].name.begin());
    entries[k].length = static_cast<std::uint8_t>(buses[k].interface.size());
    entries[k].bus = buses[k].bus;
  }
  struct stat info {};
  const bool regular = ::fstat(::fileno(file), &info) == 0 && S_ISREG(info.st_mode);
  const std::uint64_t size = regular ? static_cast<std::uint64_t>(info.st_size) : 0;
  return std::unique_ptr<CandumpReader>(
      new CandumpReader(file, name, std::span(entries.data(), buses.size()), size));
}

CandumpReader::CandumpReader(std::FILE* file, std::string_view name,
                             std::span<const BusEntry> buses, std::uint64_t file_size)
    : file_(file),
      name_(name),
      bus_count_(buses.size()),
      file_size_(file_size),
      lines_(file, kMaxCandumpLineLength) {
  std::copy(buses.begin(), buses.end(), buses_.begin());
}

CandumpReader::~CandumpReader() { std::fclose(file_); }

bool CandumpReader::find_bus(std::string_view interface, std::uint8_t& bus) const noexcept {
  if (bus_count_ == 0) {
    bus = 0;
    return true;
  }
  for (std::size_t k = 0; k < bus_count_; ++k) {
    const BusEntry& e = buses_[k];
    if (interface == std::string_view(e.name.data(), e.length)) {
      bus = e.bus;
      return true;
    }
  }
  return false;
}

void CandumpReader::count_unknown_interface(std::string_view interface) noexcept {
  if (stats_.unknown_interface++ != 0) return;
  const std::size_t n = std::min(interface.size(), kMaxInterfaceName);
  std::copy_n(interface.begin(), n, stats_.first_unknown_interface.begin());
  stats_.first_unknown_interface[n] = '\0';
  stats_.first_unknown_interface_line = lines_.line_number();
}

CandumpReadStatus CandumpReader::next(can::CanFrame& out) noexcept {
  for (;;) {
    std::string_view line;
    const LineStatus read = lines_.next(line);
    if (read == LineStatus::kEnd) return CandumpReadStatus::kEnd;
    if (read == LineStatus::kError) {
      if (error_[0] == '\0') {
        std::snprintf(error_.data(), error_.size(), "%s: line %llu: %s", name_.c_str(),
                      static_cast<unsigned long long>(lines_.line_number() + 1),
                      std::strerror(errno));
      }
      return CandumpReadStatus::kError;
    }
    ++stats_.lines;
    const CandumpLineStatus status = read == LineStatus::kTooLong
                                         ? CandumpLineStatus::kTooLong
                                         : parse_candump_line(line, parsed_);
    if (status != CandumpLineStatus::kFrame) {
      count_skipped(stats_, lines_.line_number(), status);
      continue;
    }
    std::uint8_t bus = 0;
    if (!find_bus(parsed_.interface, bus)) {
      count_unknown_interface(parsed_.interface);
      continue;
    }
    ++stats_.frames;
    if (parsed_.direction == CandumpDirection::kTx) ++stats_.frames_tx;
    out = parsed_.frame;
    out.bus = bus;
    return CandumpReadStatus::kFrame;
  }
}

}  // namespace lrodom::drivers::capture
