#include "tools/sim/wire/candump_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace lrodom::sim {
namespace {

constexpr std::size_t kMaxInterfaceName = 15;  // IFNAMSIZ - 1

bool valid_interface(std::string_view name) {
  return !name.empty() && name.size() <= kMaxInterfaceName &&
         std::all_of(name.begin(), name.end(), [](char c) {
           return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '_' || c == '.' || c == '-';
         });
}

char hex_digit(unsigned v) noexcept { return "0123456789ABCDEF"[v & 0xF]; }

}  // namespace

std::optional<CandumpWriter> CandumpWriter::open(const std::string& path, std::string& error,
                                                 std::string_view interface) {
  if (!valid_interface(interface)) {
    error = path + ": interface name '" + std::string(interface) +
            "' is not 1..15 characters of [A-Za-z0-9_.-]";
    return std::nullopt;
  }
  OutputFile file(std::fopen(path.c_str(), "w"));
  if (!file) {
    error = path + ": cannot create (" + std::strerror(errno) + ")";
    return std::nullopt;
  }
  return CandumpWriter(std::move(file), path, interface);
}

CandumpWriter::CandumpWriter(OutputFile file, std::string path,
                             std::string_view interface)
    : file_(std::move(file)), path_(std::move(path)), interface_(interface) {}

bool CandumpWriter::fail(std::string_view reason) noexcept {
  std::snprintf(error_.data(), error_.size(), "%s: %.*s", path_.c_str(),
                static_cast<int>(reason.size()), reason.data());
  return false;
}

bool CandumpWriter::write(const drivers::can::CanFrame& frame) noexcept {
  namespace can = drivers::can;
  if (!file_) return fail("write after close");
  if (frame.fd() || frame.error()) return fail("CAN FD and error frames are not written");
  if (frame.time_ns < 0) return fail("frame time before the epoch");
  const std::uint32_t id_mask = frame.extended() ? can::kExtendedIdMask : can::kStandardIdMask;
  if ((frame.id & ~id_mask) != 0) return fail("id too large for its kind");
  if (frame.len > can::kMaxClassicData) return fail("more than 8 bytes in a classic frame");
  const bool raw_dlc = frame.raw_dlc != 0 && frame.raw_dlc != frame.len;
  if (raw_dlc && (frame.len != can::kMaxClassicData || frame.raw_dlc > 15)) {
    return fail("raw DLC other than 9..15 on an 8-byte frame");
  }

  // Seconds (at most 11 digits) + fraction + interface + 8 id digits + '#' + 16 data digits.
  std::array<char, 80> text{};
  std::size_t n = static_cast<std::size_t>(
      std::snprintf(text.data(), text.size(), "(%010lld.%06lld) %s ",
                    static_cast<long long>(frame.time_ns / core::kNsPerSec),
                    static_cast<long long>(frame.time_ns % core::kNsPerSec / core::kNsPerUs),
                    interface_.c_str()));
  const unsigned id_digits = frame.extended() ? 8 : 3;
  for (unsigned d = id_digits; d-- > 0;) text[n++] = hex_digit(frame.id >> (4 * d));
  text[n++] = '#';
  if (frame.remote()) {
    text[n++] = 'R';
    if (frame.len != 0) text[n++] = hex_digit(frame.len);
  } else {
    for (std::size_t i = 0; i < frame.len; ++i) {
      text[n++] = hex_digit(frame.data[i] >> 4u);
      text[n++] = hex_digit(frame.data[i]);
    }
  }
  if (raw_dlc) {
    text[n++] = '_';
    text[n++] = hex_digit(frame.raw_dlc);
  }
  text[n++] = '\n';
  if (std::fwrite(text.data(), 1, n, file_.get()) != n) return fail(std::strerror(errno));
  return true;
}

bool CandumpWriter::close() noexcept {
  if (const char* why = finish_file(file_)) return fail(why);
  return true;
}

}  // namespace lrodom::sim
