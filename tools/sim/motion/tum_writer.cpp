#include "tools/sim/motion/tum_writer.hpp"

#include <cinttypes>
#include <cstdio>

namespace lrodom::sim {

void write_tum(std::ostream& out, core::TimeNs t, const Eigen::Vector3d& position,
               const Eigen::Quaterniond& orientation) {
  // Seconds and nanoseconds printed as integers, so no digit of the time is lost to a double.
  const bool negative = t < 0;
  const auto magnitude = negative ? -static_cast<std::uint64_t>(t) : static_cast<std::uint64_t>(t);
  const auto ns_per_sec = static_cast<std::uint64_t>(core::kNsPerSec);
  char line[256];
  const int len = std::snprintf(line, sizeof line,
                                "%s%" PRIu64 ".%09" PRIu64 " %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n",
                                negative ? "-" : "", magnitude / ns_per_sec, magnitude % ns_per_sec,
                                position.x(), position.y(), position.z(), orientation.x(),
                                orientation.y(), orientation.z(), orientation.w());
  out.write(line, len);
}

}  // namespace lrodom::sim
