#include "tools/eval/tum_trajectory.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace lrodom::eval {
namespace {

constexpr std::int64_t kNsPerSec = 1'000'000'000;
// The largest whole seconds whose nanoseconds, plus a fraction, still fit in an int64.
constexpr std::int64_t kMaxSeconds = INT64_MAX / kNsPerSec - 1;
constexpr std::array<const char*, 8> kFieldNames = {"t", "x", "y", "z", "qx", "qy", "qz", "qw"};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > begin) fields.push_back(line.substr(begin, i - begin));
  }
  return fields;
}

// [-]digits[.digits] as nanoseconds; nullopt if the text is not that or out of range.
std::optional<std::int64_t> parse_seconds_as_ns(std::string_view text) {
  const bool negative = !text.empty() && text.front() == '-';
  if (negative) text.remove_prefix(1);
  const std::size_t point = text.find('.');
  const std::string_view whole = text.substr(0, point);
  const std::string_view fraction =
      point == std::string_view::npos ? std::string_view{} : text.substr(point + 1);
  if (whole.empty() || (point != std::string_view::npos && fraction.empty())) return std::nullopt;
  std::int64_t seconds = 0;
  for (const char c : whole) {
    if (!is_digit(c)) return std::nullopt;
    seconds = seconds * 10 + (c - '0');
    if (seconds > kMaxSeconds) return std::nullopt;
  }
  std::int64_t ns = 0;
  std::int64_t digit_weight = kNsPerSec / 10;
  for (std::size_t i = 0; i < fraction.size(); ++i) {
    const char c = fraction[i];
    if (!is_digit(c)) return std::nullopt;
    if (i < 9) {
      ns += (c - '0') * digit_weight;
      digit_weight /= 10;
    } else if (i == 9 && c >= '5') {
      ++ns;  // rounds to the nearest nanosecond; the digits after the tenth cannot change that
    }
  }
  const std::int64_t total = seconds * kNsPerSec + ns;
  return negative ? -total : total;
}

std::optional<double> parse_finite(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::string format_seconds(std::int64_t t) {
  const bool negative = t < 0;
  const auto magnitude = negative ? -static_cast<std::uint64_t>(t) : static_cast<std::uint64_t>(t);
  const auto ns_per_sec = static_cast<std::uint64_t>(kNsPerSec);
  char text[32];
  std::snprintf(text, sizeof text, "%s%" PRIu64 ".%09" PRIu64, negative ? "-" : "",
                magnitude / ns_per_sec, magnitude % ns_per_sec);
  return text;
}

class LineReader {
 public:
  LineReader(const std::string& source_name, std::size_t line_number)
      : source_name_(source_name), line_number_(line_number) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(source_name_ + ":" + std::to_string(line_number_) + ": " + what);
  }

  StampedPose parse(const std::vector<std::string_view>& fields) const {
    if (fields.size() != kFieldNames.size()) {
      fail(std::to_string(fields.size()) + " fields, expected 8 (t x y z qx qy qz qw)");
    }
    StampedPose pose;
    const std::optional<std::int64_t> time_ns = parse_seconds_as_ns(fields[0]);
    if (!time_ns) {
      fail("time '" + std::string(fields[0]) +
           "' is not decimal seconds ([-]digits[.digits]) within int64 nanoseconds");
    }
    pose.time_ns = *time_ns;
    std::array<double, 7> values{};
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::optional<double> value = parse_finite(fields[i + 1]);
      if (!value) {
        fail(std::string(kFieldNames[i + 1]) + " '" + std::string(fields[i + 1]) +
             "' is not a finite number");
      }
      values[i] = *value;
    }
    pose.position = {values[0], values[1], values[2]};
    pose.orientation = Eigen::Quaterniond(values[6], values[3], values[4], values[5]);
    const double norm = pose.orientation.norm();
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      fail("quaternion norm " + std::to_string(norm) + " is not 1 (tolerance " +
           std::to_string(kQuaternionNormTolerance) + ")");
    }
    pose.orientation.normalize();
    return pose;
  }

 private:
  const std::string& source_name_;
  std::size_t line_number_;
};

}  // namespace

Trajectory read_tum(std::istream& in, const std::string& source_name) {
  Trajectory trajectory;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string_view> fields = split_fields(line);
    if (fields.empty() || fields.front().front() == '#') continue;
    const LineReader reader(source_name, line_number);
    const StampedPose pose = reader.parse(fields);
    if (!trajectory.empty() && pose.time_ns <= trajectory.back().time_ns) {
      reader.fail("time " + format_seconds(pose.time_ns) + " is not after the previous pose's " +
                  format_seconds(trajectory.back().time_ns));
    }
    trajectory.push_back(pose);
  }
  if (in.bad()) throw std::runtime_error(source_name + ": read error");
  return trajectory;
}

Trajectory read_tum_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": " + std::strerror(errno));
  return read_tum(in, path);
}

void write_tum_pose(std::ostream& out, const StampedPose& pose) {
  const Eigen::Vector3d& p = pose.position;
  const Eigen::Quaterniond& q = pose.orientation;
  // 17 significant digits give every double back exactly, and bound the line's length.
  char line[256];
  const int length = std::snprintf(
      line, sizeof line, "%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
      format_seconds(pose.time_ns).c_str(), p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w());
  out.write(line, length);
}

void write_tum(std::ostream& out, const Trajectory& trajectory) {
  for (const StampedPose& pose : trajectory) write_tum_pose(out, pose);
}

}  // namespace lrodom::eval
