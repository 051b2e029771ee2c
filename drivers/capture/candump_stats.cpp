#include "drivers/capture/candump_stats.hpp"

#include <string_view>

namespace lrodom::drivers::capture {

void count_skipped(CandumpStats& stats, std::uint64_t line, CandumpLineStatus status) noexcept {
  switch (status) {
    case CandumpLineStatus::kFrame:
      return;
    case CandumpLineStatus::kNotARecord:
      ++stats.comments;
      return;
    case CandumpLineStatus::kTooLong:
      ++stats.too_long;
      break;
    default:
      ++stats.malformed;
      ++stats.malformed_by_reason[static_cast<std::size_t>(status)];
      break;
  }
  if (stats.problem_count < stats.first_problems.size()) {
    stats.first_problems[stats.problem_count++] = {line, status};
  }
}

std::string to_string(const CandumpStats& s) {
  std::string out;
  const auto add = [&out](std::string_view name, std::uint64_t value, bool always = false) {
    if (value == 0 && !always) return;
    if (!out.empty()) out += ' ';
    out.append(name).append("=").append(std::to_string(value));
  };
  add("lines", s.lines, true);
  add("frames", s.frames, true);
  add("frames_tx", s.frames_tx);
  add("comments", s.comments);
  add("too_long", s.too_long);
  add("malformed", s.malformed);
  if (s.malformed != 0) {
    out += " [";
    bool first = true;
    for (std::size_t k = 0; k < s.malformed_by_reason.size(); ++k) {
      if (s.malformed_by_reason[k] == 0) continue;
      if (!first) out += ", ";
      first = false;
      out.append(to_string(static_cast<CandumpLineStatus>(k)))
          .append("=")
          .append(std::to_string(s.malformed_by_reason[k]));
    }
    out += ']';
  }
  add("unknown_interface", s.unknown_interface);
  if (s.unknown_interface != 0) {
    out.append(" (first '").append(s.first_unknown_interface.data()).append("' at line ");
    out.append(std::to_string(s.first_unknown_interface_line)).append(")");
  }
  if (s.problem_count != 0) {
    out += " (";
    for (std::size_t k = 0; k < s.problem_count; ++k) {
      if (k != 0) out += "; ";
      out.append("line ").append(std::to_string(s.first_problems[k].line)).append(": ");
      out.append(to_string(s.first_problems[k].status));
    }
    if (s.malformed + s.too_long > s.problem_count) out += "; ...";
    out += ')';
  }
  return out;
}

}  // namespace lrodom::drivers::capture
